// The replay reads gaussian_see from the recording alone. The bundled sample's sees are redrawn
// from the .rcg truth with rcssserver's gaussian formula (fixed seed): every named flag, the ball
// and every numbered player get max(0, N(d, sigma)) printed unrounded and dist_chg
// recomputed as GaussianObservation::calcVel does; directions, dir_chg and lines stay as
// recorded; anonymous and close objects are left out (which one they are is unknown). Replayed
// with the server's "(ok gaussian_see)" after the init, as a recording made with --gaussian-see
// holds it, the denoiser is clearly better than on the very same file without that line (read as
// quantised distances). The same on a subset of match-01 when ../shared/data is there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <unistd.h>

#include "rcss/landmarks.h"
#include "rcss/sexp.h"
#include "replay/denoise_replay.h"
#include "replay/gz_line_reader.h"
#include "replay/rcg_reader.h"
#include "support/server_messages.h"
#include "support/shared_data.h"
#include "world/vision_band.h"

namespace parallax::replay {
namespace {

namespace fs = std::filesystem;

struct Rewrite {
  int sees = 0;
  int ball_seen = 0, ball_aligned = 0;  // recorded ball distance = the quantised print of the truth
};

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // the server's stream: 6 significant digits
  return buf;
}

// One see redrawn with gaussian distances from `show`, as seen by (side, unum) of team `team`.
std::string gaussian_see(const rcss::SExp& see, const RcgShow& show, char side, int unum, const std::string& team,
                         std::mt19937& rng, Rewrite& stats) {
  const RcgPlayer& me = show.players[RcgShow::index(side, unum)];
  const geom::Vec2 focus = me.pos + geom::polar(me.focus_dist, me.body + me.neck + me.focus_dir);
  rcss::SExp out;
  out.kind = rcss::SExp::Kind::kList;
  out.items = {see.items[0], see.items[1]};
  const test::GaussianRates rates;
  for (std::size_t i = 2; i < see.items.size(); ++i) {
    rcss::SExp obj = see.items[i];
    if (!obj.is_list() || obj.items.empty() || !obj.items[0].is_list() || obj.items[0].items.empty()) continue;
    const rcss::SExp& name = obj.items[0];
    const std::string kind = name.items[0].text;
    if (kind == "l") {  // lines keep the quantisation
      out.items.push_back(obj);
      continue;
    }
    geom::Vec2 pos, vel(0, 0);
    bool flag = false;
    if (kind == "f" || kind == "g") {
      std::string full;
      for (const auto& a : name.items) full += (full.empty() ? "" : " ") + a.text;
      const auto idx = rcss::landmark_index(full);
      if (!idx) continue;
      pos = rcss::landmark(*idx).pos;  // names are global: both sides' (f l t) is the same flag
      flag = true;
    } else if (kind == "b") {
      pos = show.ball.pos;
      vel = show.ball.vel;
    } else if (kind == "p" && name.items.size() >= 3 && name.items[1].is_string()) {
      const char s = name.items[1].text == team ? side : (side == 'l' ? 'r' : 'l');
      const auto n = name.items[2].integer();
      if (!n || *n < 1 || *n > 11) continue;
      const RcgPlayer& p = show.players[RcgShow::index(s, *n)];
      pos = p.pos;
      vel = p.vel;
    } else {
      continue;  // anonymous or close objects: which one is unknown, so they are left out
    }
    if (obj.items.size() < 3) continue;
    const double d = (pos - me.pos).norm(), fd = (pos - focus).norm();
    if (!(d > 1e-6)) continue;
    if (kind == "b") {
      ++stats.ball_seen;
      const double recorded = obj.items[1].number().value_or(-1);
      stats.ball_aligned += std::fabs(recorded - world::printed_distance(d, fd, 0.1)) < 1e-6;
    }
    const double noisy = flag ? test::gaussian_distance(d, fd, rates.land_rate, rates.land_focus_rate, rng)
                              : test::gaussian_distance(d, fd, rates.rate, rates.focus_rate, rng);
    obj.items[1].text = number_text(noisy);
    if (obj.items.size() >= 5) {
      const geom::Vec2 e = (pos - me.pos) / d;
      const double raw = (vel - me.vel).dot(e);
      obj.items[3].text = number_text(world::quantize(raw * (noisy / d), 0.01));
    }
    out.items.push_back(obj);
  }
  ++stats.sees;
  return rcss::to_string(out);
}

// The truth: the last show of each time.
using Truth = std::map<int, RcgShow>;
Truth read_truth(const fs::path& rcg) {
  std::string err;
  const auto log = read_rcg(rcg.string(), &err);
  EXPECT_TRUE(log.has_value()) << err;
  Truth at;
  if (log)
    for (const auto& s : log->shows) at[s.time] = s;
  return at;
}

// Copies one observer's messages with every see redrawn; with `ok_line`, "(ok gaussian_see)"
// right after the init, where a recording made with --gaussian-see has it.
Rewrite rewrite_ocl(const fs::path& in_path, const fs::path& out_path, char side, int unum, const std::string& team,
                    const Truth& truth, bool ok_line, unsigned seed) {
  GzLineReader in(in_path.string());
  EXPECT_TRUE(in.is_open()) << in_path;
  std::ofstream out(out_path);
  std::mt19937 rng(seed);
  Rewrite stats;
  std::string line;
  while (in.next(line)) {
    if (line.rfind("(see ", 0) == 0) {
      const auto e = rcss::read_sexp(line);
      const auto t = e.value && e.value->items.size() > 1 ? e.value->items[1].integer() : std::nullopt;
      if (t && truth.count(*t)) {
        out << gaussian_see(*e.value, truth.at(*t), side, unum, team, rng, stats) << "\n";
        continue;
      }
    }
    out << line << "\n";
    if (ok_line && line.rfind("(init ", 0) == 0) out << "(ok gaussian_see)\n";
  }
  return stats;
}

// A match directory for the replay: `src`'s truth and commands, and the first `per_side`
// players of each side (TEAM-N.ocl.gz) with their sees redrawn (the same draws with or without
// the ok line).
Rewrite write_gaussian_match(const fs::path& src, const fs::path& dir, int per_side, bool ok_line) {
  fs::create_directories(dir);
  for (const char* f : {"match.rcg.gz", "match.rcl.gz"})
    if (fs::exists(src / f)) fs::copy_file(src / f, dir / f, fs::copy_options::overwrite_existing);
  const Truth truth = read_truth(src / "match.rcg.gz");
  Rewrite all;
  for (const char* side_dir : {"left", "right"}) {
    if (!fs::is_directory(src / side_dir)) continue;
    fs::create_directories(dir / side_dir);
    std::vector<std::pair<int, fs::path>> files;
    for (const auto& e : fs::directory_iterator(src / side_dir)) {
      const std::string name = e.path().filename().string();
      const auto dot = name.find(".ocl"), dash = name.rfind('-', dot);
      if (dot == std::string::npos || dash == std::string::npos) continue;
      const std::string num = name.substr(dash + 1, dot - dash - 1);
      if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) continue;  // coach
      files.emplace_back(std::stoi(num), e.path());
    }
    std::sort(files.begin(), files.end());
    if (static_cast<int>(files.size()) > per_side) files.resize(per_side);
    for (const auto& [unum, path] : files) {
      const std::string name = path.filename().string();
      const std::string team = name.substr(0, name.rfind('-'));
      const char side = side_dir[0];
      const Rewrite r = rewrite_ocl(path, dir / side_dir / (team + "-" + std::to_string(unum) + ".ocl"), side, unum,
                                    team, truth, ok_line, 1000u * (side == 'r') + unum);
      all.sees += r.sees, all.ball_seen += r.ball_seen, all.ball_aligned += r.ball_aligned;
    }
  }
  return all;
}

double seen_mean(const ReplayReport& r, int cls) {
  return summarize(r.estimators.at("denoiser").classes[cls].seen).mean;
}

struct Pair {
  ReplayReport g, q;  // with and without the ok line
  Rewrite rewrite;
  std::string measured;
};
Pair replay_both(const fs::path& src, int per_side) {
  const fs::path root = fs::temp_directory_path() / ("parallax-gaussian-replay-" + std::to_string(getpid()));
  Pair p;
  p.rewrite = write_gaussian_match(src, root / "with_ok", per_side, true);
  write_gaussian_match(src, root / "without_ok", per_side, false);
  ReplayOptions opt;
  opt.estimators = {world::Estimator::kDenoiser};
  opt.max_players_per_side = per_side;
  p.g = replay_match((root / "with_ok").string(), opt);
  p.q = replay_match((root / "without_ok").string(), opt);
  fs::remove_all(root);
  p.measured = "seen, with the ok line vs without:";
  for (int c = 0; c < 4; ++c)
    p.measured += std::string(" ") + kClassNames[c] + " " + std::to_string(seen_mean(p.g, c)) + " vs " +
                  std::to_string(seen_mean(p.q, c));
  return p;
}

TEST(GaussianReplay, OkLineInTheRecordingSwitchesTheReplayToGaussian) {
  const Pair p = replay_both(fs::path(PARALLAX_SOURCE_DIR) / "data/sample", 11);
  // The redrawing uses the right truth: nearly every recorded ball distance is exactly what the
  // quantisation prints for the true distance at that time.
  ASSERT_GT(p.rewrite.sees, 300);
  ASSERT_GT(p.rewrite.ball_seen, 200);
  EXPECT_GT(p.rewrite.ball_aligned, 0.9 * p.rewrite.ball_seen) << p.rewrite.ball_aligned << " of " << p.rewrite.ball_seen;
  ASSERT_GT(p.g.estimators.at("denoiser").classes[0].seen.size(), 200u);
  // Measured: self 0.043 vs 0.068 m, opponents 0.275 vs 0.301, ball 0.229 vs 0.254. Over eight
  // other seeds self is 0.54-0.80 of the quantised reading and opponents always below it; the
  // ball's gain (6 % on match-01, below) is inside this sample's noise (185 sightings, two seeds
  // of eight a little worse), so it is only kept from getting clearly worse.
  EXPECT_LT(seen_mean(p.g, 0), 0.85 * seen_mean(p.q, 0)) << p.measured;
  EXPECT_LT(seen_mean(p.g, 3), seen_mean(p.q, 3)) << p.measured;
  EXPECT_LT(seen_mean(p.g, 1), 1.05 * seen_mean(p.q, 1)) << p.measured;
}

TEST(GaussianReplay, Match01SubsetGaussianMargins) {
  const auto src = test::shared_data_dir() / "match-01";
  if (!fs::exists(src / "match.rcg.gz")) GTEST_SKIP() << "no " << src;
  // Players 1 and 2 of each side, a full match (4904 play-on cycles).
  const Pair p = replay_both(src, 2);
  EXPECT_EQ(p.g.observers, 4);
  EXPECT_GT(p.rewrite.ball_aligned, 0.95 * p.rewrite.ball_seen);
  // Measured: self 0.038 vs 0.073, ball 0.692 vs 0.737, teammates 0.289 vs 0.335, opponents
  // 0.359 vs 0.392.
  EXPECT_LT(seen_mean(p.g, 0), 0.7 * seen_mean(p.q, 0)) << p.measured;
  EXPECT_LT(seen_mean(p.g, 1), 0.96 * seen_mean(p.q, 1)) << p.measured;
  EXPECT_LT(seen_mean(p.g, 2), 0.92 * seen_mean(p.q, 2)) << p.measured;
  EXPECT_LT(seen_mean(p.g, 3), 0.95 * seen_mean(p.q, 3)) << p.measured;
  EXPECT_LT(seen_mean(p.g, 0), 0.05) << p.measured;
}

}  // namespace
}  // namespace parallax::replay
