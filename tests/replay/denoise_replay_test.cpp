// The replay benchmark on recorded data: the bundled sample (always present) and a subset of
// match-01's players (skipped without ../shared/data), asserting the denoiser's measured margins.
#include "replay/denoise_replay.h"

#include <gtest/gtest.h>

#include <sstream>

#include "support/shared_data.h"

namespace parallax::replay {
namespace {

double mean_of(const ReplayReport& r, const char* est, int cls, bool seen = true) {
  const auto& c = r.estimators.at(est).classes[cls];
  return summarize(seen ? c.seen : c.all).mean;
}

TEST(DenoiseReplay, BundledSampleRunsAndDenoiserBeatsBaseline) {
  const std::string dir = std::string(PARALLAX_SOURCE_DIR) + "/data/sample";
  ReplayOptions opt;
  const ReplayReport r = replay_match(dir, opt);
  EXPECT_GT(r.cycles, 300);
  EXPECT_EQ(r.observers, 1);
  for (int c = 0; c < 4; ++c) {
    EXPECT_GT(r.estimators.at("denoiser").classes[c].seen.size(), 100u) << kClassNames[c];
    EXPECT_LT(mean_of(r, "denoiser", c), mean_of(r, "baseline", c)) << kClassNames[c];
  }
  EXPECT_LT(mean_of(r, "denoiser", 0), 0.06);
  std::ostringstream json;
  write_json(r, json);
  EXPECT_NE(json.str().find("\"seen_bands\""), std::string::npos);
  EXPECT_NE(json.str().find("\"recent\""), std::string::npos);
}

TEST(DenoiseReplay, RecordedCommandsReachTheWorldModel) {
  // The .rcl's turns, necks and kicks are what the live player hands on_commands_sent. Without
  // them a turn leaves the head unknown until the next see, and the dead-reckoned step between
  // sees goes off in the old direction: on the sample, self over all cycles was 0.029 m without
  // them and 0.016 m with them (both read their arguments from the first one on).
  const std::string dir = std::string(PARALLAX_SOURCE_DIR) + "/data/sample";
  ReplayOptions with;
  with.estimators = {world::Estimator::kDenoiser};
  ReplayOptions without = with;
  without.use_commands = false;
  const double a = mean_of(replay_match(dir, with), "denoiser", 0, false);
  const double b = mean_of(replay_match(dir, without), "denoiser", 0, false);
  EXPECT_LT(a, 0.7 * b);
  EXPECT_LT(a, 0.02);
}

TEST(DenoiseReplay, Match01SubsetMargins) {
  const auto dir = test::shared_data_dir() / "match-01";
  if (!std::filesystem::exists(dir / "match.rcg.gz")) GTEST_SKIP() << "no " << dir;
  ReplayOptions opt;
  opt.max_players_per_side = 3;
  const ReplayReport r = replay_match(dir.string(), opt);
  EXPECT_EQ(r.observers, 6);
  // Self: well under 6 cm and below B0, whose flag-only fix (the average of the positions every
  // flag allows) must itself stay a fair baseline, near librcsc's 4-5 cm, not a strawman.
  EXPECT_LT(mean_of(r, "denoiser", 0), 0.06);
  EXPECT_LT(mean_of(r, "denoiser", 0), 0.7 * mean_of(r, "baseline", 0));
  EXPECT_LT(mean_of(r, "baseline", 0), 0.08);
  // Over all play-on cycles, sees or not (issue 13's target: at most 0.035 m).
  EXPECT_LT(mean_of(r, "denoiser", 0, false), 0.025);
  // Ball, teammates, opponents when seen: clearly below B0.
  EXPECT_LT(mean_of(r, "denoiser", 1), 0.85 * mean_of(r, "baseline", 1));
  EXPECT_LT(mean_of(r, "denoiser", 2), mean_of(r, "baseline", 2) - 0.07);
  EXPECT_LT(mean_of(r, "denoiser", 3), mean_of(r, "baseline", 3) - 0.07);
  // In every distance band, not worse than B0 by more than a centimetre.
  for (int c = 2; c <= 3; ++c)
    for (int b = 0; b < 3; ++b) {
      const auto& d = r.estimators.at("denoiser").classes[c].seen_bands[b];
      const auto& z = r.estimators.at("baseline").classes[c].seen_bands[b];
      if (d.size() < 200) continue;
      EXPECT_LT(summarize(d).mean, summarize(z).mean + 0.01) << kClassNames[c] << " " << kBandNames[b];
    }
  // Opponents 1-3 cycles after a sighting: at least 20 % below B0.
  const auto& od = r.estimators.at("denoiser").classes[3].recent;
  const auto& ob = r.estimators.at("baseline").classes[3].recent;
  EXPECT_LT(summarize(od).mean, 0.8 * summarize(ob).mean);
}

}  // namespace
}  // namespace parallax::replay
