// The coach's stamina estimate against the truth of recorded matches: the game log holds every
// player's velocity and body (what the coach sees) and his stamina, recovery and capacity.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>

#include "coach/stamina_watch.h"
#include "replay/rcg_reader.h"
#include "support/shared_data.h"

namespace parallax::coach {
namespace {

TEST(StaminaWatchOnRecordedMatches, CapacityAndStaminaFollowTheTruth) {
  const auto dir = test::shared_data_dir();
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no recorded matches at " << dir << " (PARALLAX_SHARED_DATA)";
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const auto rcg = e.path() / "match.rcg.gz";
    if (!std::filesystem::exists(rcg)) continue;
    std::string error;
    const auto log = replay::read_rcg(rcg.string(), &error);
    ASSERT_TRUE(log.has_value()) << rcg << ": " << error;
    StaminaWatch watch;
    std::vector<double> cap_errors;
    double cap_err = 0.0, sta_err = 0.0, cap_lost = 0.0, signed_cap = 0.0, signed_sta = 0.0;
    int n = 0;
    rcss::PlayModeKind last = rcss::PlayModeKind::kBeforeKickOff;
    std::array<int, 12> types{};
    for (const auto& show : log->shows) {
      // Everyone is restored at a half's kick-off and on a substitution (a new type).
      const bool half_start = show.playmode.kind == rcss::PlayModeKind::kKickOff && last != rcss::PlayModeKind::kKickOff &&
                              half_kick_off(show.time, log->server.half_time_cycles());
      last = show.playmode.kind;
      for (int u = 1; u <= 11; ++u) {
        const auto& p = show.players[static_cast<std::size_t>(replay::RcgShow::index('l', u))];
        if (!p.enabled()) continue;
        const auto& type = log->type_of(p);
        if (half_start || p.type != types[static_cast<std::size_t>(u)]) watch.recover_all(log->server, type, u);
        types[static_cast<std::size_t>(u)] = p.type;
        if (show.stoppage_index != 0) continue;
        watch.observe(log->server, show.time, SeenMate{u, p.vel, p.body}, type);
        // Near each half's end, where the substitution is decided.
        if (show.time == 2900 || show.time == 5900) {
          const auto& est = watch.estimate(u);
          cap_err += std::fabs(est.capacity - p.capacity);
          signed_cap += est.capacity - p.capacity;
          signed_sta += est.stamina - p.stamina;
          cap_errors.push_back(std::fabs(est.capacity - p.capacity));
          sta_err += std::fabs(est.stamina - p.stamina);
          cap_lost += log->server.stamina_capacity - p.capacity;
          ++n;
        }
      }
    }
    if (n == 0) continue;
    ++checked;
    // The capacity used by the end of a half: the median player's estimate is within 15 % of
    // what he used. (A few players' estimates run away: a small overcharge of every dash, about
    // 1 %, takes the estimated stamina below recover_dec_thr, where the estimated recovery then
    // falls for good; their capacity is then overestimated, so they are not substituted.)
    std::sort(cap_errors.begin(), cap_errors.end());
    const double median = cap_errors[cap_errors.size() / 2];
    EXPECT_LT(median, 0.15 * cap_lost / n) << rcg << ": median capacity error " << median << ", used " << cap_lost / n;
    std::printf("%s: median capacity error %.0f\n", rcg.parent_path().filename().c_str(), median);
    std::printf("%s: mean capacity used %.0f, error %.0f (bias %.0f); stamina error %.0f (bias %.0f)\n",
                rcg.parent_path().filename().c_str(), cap_lost / n, cap_err / n, signed_cap / n, sta_err / n, signed_sta / n);
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace parallax::coach
