// The match analysis on small hand-built game logs: each test writes an rcg (v6 text) cycle by
// cycle, reads it with the real reader and checks what the analysis makes of it.
#include "analysis/match_analysis.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/report.h"
#include "replay/rcg_reader.h"
#include "support/shared_data.h"

namespace parallax::analysis {
namespace {

// Writes a game log: players stand where they are put, the ball moves as the server moves it
// (decay 0.94, no noise) unless a kick gives it a new velocity.
class LogBuilder {
 public:
  LogBuilder() {
    lines_.push_back("ULG6");
    lines_.push_back("(team 0 Left Right 0 0)");
    for (int u = 1; u <= 11; ++u) {
      put('l', u, Vec2(-10.0 - u, 0.0));
      put('r', u, Vec2(10.0 + u, 0.0));
    }
    mode("play_on");
  }
  void put(char side, int unum, Vec2 pos) { players_[{side, unum}].pos = pos; }
  // This step `side unum` kicks the ball (where it stands now) to leave at `vel`.
  void kick(char side, int unum, Vec2 vel) {
    ++players_[{side, unum}].kicks;
    ball_vel_ = vel / 0.94;  // the show's velocity is after one decay
  }
  // `side unum` comes to the ball, kicks it to leave at `vel`, then `steps` steps pass.
  void touch(char side, int unum, Vec2 vel, int steps) {
    put(side, unum, ball());
    kick(side, unum, vel);
    step(steps);
  }
  void tackle(char side, int unum, bool success, Vec2 vel) {
    auto& p = players_[{side, unum}];
    ++p.tackles;
    p.state |= success ? replay::state_bit::kTackle : replay::state_bit::kTackle | replay::state_bit::kTackleFault;
    if (success) ball_vel_ = vel / 0.94;
  }
  void catch_ball(char side, int unum) {
    auto& p = players_[{side, unum}];
    ++p.catches;
    p.state |= replay::state_bit::kCatch;
    ball_vel_ = Vec2::Zero();
  }
  void mode(const std::string& m) { lines_.push_back("(playmode " + std::to_string(time_ + 1) + " " + m + ")"); }
  void score(int l, int r) { lines_.push_back("(team " + std::to_string(time_) + " Left Right " + std::to_string(l) + " " + std::to_string(r) + ")"); }
  void place_ball(Vec2 pos) {
    ball_ = pos;
    ball_vel_ = Vec2::Zero();
  }
  // One step: the ball moves, a show is written.
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      ++time_;
      ball_ += ball_vel_;
      ball_vel_ *= 0.94;
      lines_.push_back(show());
      for (auto& [k, p] : players_) p.state = k.second == 1 ? 0x9u : 0x1u;
    }
  }
  Vec2 ball() const { return ball_; }
  int time() const { return time_; }
  std::string text() const {
    std::string s;
    for (const auto& l : lines_) s += l + "\n";
    return s;
  }
  std::filesystem::path write(const std::string& name) const {
    const auto path = std::filesystem::temp_directory_path() / ("parallax_analysis_" + name + ".rcg");
    std::ofstream(path) << text();
    return path;
  }
  MatchAnalysis analyse_it(const std::string& name) const {
    const auto path = write(name);
    std::string err;
    const auto log = replay::read_rcg(path.string(), &err);
    EXPECT_TRUE(log) << err;
    EXPECT_TRUE(log->problems.empty());
    std::filesystem::remove(path);
    return analyse(*log, name);
  }

 private:
  struct P {
    Vec2 pos = Vec2::Zero();
    int kicks = 0, tackles = 0, catches = 0;
    unsigned state = 0x1;
  };
  std::string show() const {
    char buf[256];
    std::ostringstream out;
    std::snprintf(buf, sizeof buf, "(show %d ((b) %.4f %.4f %.4f %.4f)", time_, ball_.x(), ball_.y(),
                  ball_vel_.x(), ball_vel_.y());
    out << buf;
    for (const auto& [k, p] : players_) {
      const unsigned state = p.state | (k.second == 1 ? replay::state_bit::kGoalie : 0u);
      std::snprintf(buf, sizeof buf,
                    " ((%c %d) 0 0x%x %.4f %.4f 0 0 0 0 (v h 90) (fp 0 0) (s 7000 1 1 130000) "
                    "(c %d 0 0 %d 0 0 0 0 %d 0 0 0))",
                    k.first, k.second, state, p.pos.x(), p.pos.y(), p.kicks, p.catches, p.tackles);
      out << buf;
    }
    out << ")";
    return out.str();
  }
  std::vector<std::string> lines_;
  std::map<std::pair<char, int>, P> players_;
  Vec2 ball_ = Vec2::Zero(), ball_vel_ = Vec2::Zero();
  int time_ = 0;
};

TEST(MatchAnalysis, CompletedPassToATeammate) {
  LogBuilder b;
  b.step(3);
  b.touch('l', 6, Vec2(2.0, 0.0), 8);
  b.touch('l', 8, Vec2(0.5, 0.0), 5);
  const MatchAnalysis m = b.analyse_it("completed");
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(m.passes[0].result, PassResult::kCompleted);
  EXPECT_EQ(m.passes[0].from, 6);
  EXPECT_EQ(m.passes[0].to, 8);
  EXPECT_TRUE(m.passes[0].forward);
  EXPECT_NEAR(m.passes[0].length, 2.0 / 0.94 * (1 - std::pow(0.94, 8)) / 0.06, 0.01);
  EXPECT_EQ(m.left.passes_attempted, 1);
  EXPECT_EQ(m.left.passes_completed, 1);
  EXPECT_EQ(m.left.players[5].passes_completed, 1);
  EXPECT_EQ(m.left.players[7].touches, 1);
  EXPECT_EQ(m.right.passes_attempted, 0);
  // The left side touched last from the first kick on.
  EXPECT_GT(m.left.possession, 0.7);
  EXPECT_DOUBLE_EQ(m.right.possession, 0.0);
}

TEST(MatchAnalysis, InterceptedPassAndSlowLoss) {
  LogBuilder b;
  b.step(2);
  b.touch('l', 6, Vec2(2.5, 0.0), 6);
  b.put('r', 4, b.ball());
  b.kick('r', 4, Vec2(-0.6, 0.0));  // a slow touch: not a pass
  b.step(3);
  b.touch('l', 7, Vec2(0.0, 1.0), 3);
  const MatchAnalysis m = b.analyse_it("intercepted");
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(m.passes[0].result, PassResult::kIntercepted);
  EXPECT_EQ(m.passes[0].to, 0);
  EXPECT_EQ(m.left.passes_intercepted, 1);
  EXPECT_EQ(m.right.passes_attempted, 0);
  EXPECT_EQ(m.right.possession_lost, 1);
}

TEST(MatchAnalysis, PassThatGoesOut) {
  LogBuilder b;
  b.step(2);
  b.touch('l', 3, Vec2(0.0, 2.8), 15);
  b.mode("kick_in_r");
  b.place_ball(Vec2(b.ball().x(), 34.0));
  b.step(5);
  const MatchAnalysis m = b.analyse_it("out");
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(m.passes[0].result, PassResult::kOut);
  EXPECT_EQ(m.left.passes_out, 1);
  EXPECT_EQ(m.left.passes_completed, 0);
  EXPECT_EQ(m.right.set_plays.at("kick_in"), 1);
}

TEST(MatchAnalysis, DribbleEndingInAPass) {
  LogBuilder b;
  b.step(2);
  for (int k = 0; k < 4; ++k) {  // four pushes of the ball, the player following it
    b.put('l', 9, b.ball());
    b.kick('l', 9, Vec2(0.8, 0.0));
    b.step(2);
  }
  b.touch('l', 9, Vec2(0.0, 2.0), 6);
  b.touch('l', 10, Vec2(0.3, 0.0), 2);
  const MatchAnalysis m = b.analyse_it("dribble");
  ASSERT_EQ(m.dribbles.size(), 1u);
  EXPECT_EQ(m.dribbles[0].unum, 9);
  EXPECT_EQ(m.dribbles[0].kicks, 5);
  EXPECT_EQ(m.dribbles[0].end_kind, DribbleEnd::kPass);
  EXPECT_GE(geom::dist(m.dribbles[0].start, m.dribbles[0].end), kDribbleLength);
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(m.passes[0].to, 10);
  EXPECT_EQ(m.left.dribbles, 1);
}

TEST(MatchAnalysis, ShotSavedByTheGoalie) {
  LogBuilder b;
  b.place_ball(Vec2(35.0, 2.0));
  b.step(2);
  b.touch('l', 9, Vec2(2.7, 0.1), 5);
  b.put('r', 1, b.ball());
  b.catch_ball('r', 1);
  b.step(1);
  b.mode("free_kick_r");
  b.step(3);
  const MatchAnalysis m = b.analyse_it("saved");
  ASSERT_EQ(m.shots.size(), 1u);
  EXPECT_TRUE(m.shots[0].on_target);
  EXPECT_EQ(m.shots[0].result, ShotResult::kSaved);
  EXPECT_EQ(m.left.shots, 1);
  EXPECT_EQ(m.left.shots_on_target, 1);
  EXPECT_EQ(m.left.shots_saved, 1);
  EXPECT_EQ(m.right.catches, 1);
  EXPECT_EQ(m.left.passes_attempted, 0);  // a shot is not a pass
}

TEST(MatchAnalysis, WideKickIsNoShot) {
  LogBuilder b;
  b.place_ball(Vec2(35.0, 2.0));
  b.step(2);
  b.put('l', 9, b.ball());
  b.kick('l', 9, Vec2(2.2, 1.4));  // crosses the goal line far wide of the post
  b.step(12);
  b.mode("goal_kick_r");
  b.step(2);
  const MatchAnalysis m = b.analyse_it("wide");
  EXPECT_EQ(m.left.shots, 0);
  EXPECT_EQ(m.left.passes_out, 1);
}

TEST(MatchAnalysis, GoalAndItsTouchChain) {
  LogBuilder b;
  b.place_ball(Vec2(-20.0, 0.0));
  b.step(2);
  b.touch('r', 6, Vec2(-1.5, 0.8), 7);
  b.touch('r', 9, Vec2(-0.6, 0.0), 2);
  b.put('r', 9, b.ball());
  const Vec2 shot_from = b.ball();
  const Vec2 to_goal = (Vec2(-52.5, 1.0) - shot_from).normalized();
  b.kick('r', 9, to_goal * 2.9);
  b.step(12);
  ASSERT_LT(b.ball().x(), -52.5);
  b.mode("goal_r");
  b.score(0, 1);
  b.step(3);
  const MatchAnalysis m = b.analyse_it("goal");
  EXPECT_EQ(m.right.goals, 1);
  EXPECT_EQ(m.score_right, 1);
  EXPECT_TRUE(m.warnings.empty());
  ASSERT_EQ(m.right.goals_detail.size(), 1u);
  const GoalDetail& g = m.right.goals_detail[0];
  EXPECT_EQ(g.scorer, 9);
  EXPECT_FALSE(g.own_goal);
  EXPECT_NEAR(g.shot_pos.x(), shot_from.x(), 1e-3);
  ASSERT_EQ(g.chain.size(), 3u);
  EXPECT_EQ(g.chain[0].unum, 6);
  EXPECT_EQ(g.chain[0].time, 3);
  EXPECT_EQ(g.chain[2].unum, 9);
  ASSERT_EQ(m.shots.size(), 1u);
  EXPECT_EQ(m.shots[0].result, ShotResult::kGoal);
  EXPECT_EQ(m.right.passes_completed, 1);
  // The goal the analysis counts must be the log's score: a mismatch is reported, not hidden.
  LogBuilder wrong = b;
  wrong.score(0, 2);
  EXPECT_FALSE(wrong.analyse_it("goal_wrong").warnings.empty());
}

TEST(MatchAnalysis, TackleIntoTheGoalIsAShot) {
  LogBuilder b;
  b.place_ball(Vec2(44.0, 3.0));
  b.step(2);
  b.put('l', 11, b.ball());
  b.tackle('l', 11, true, (Vec2(52.5, 1.0) - b.ball()).normalized() * 2.5);
  b.step(6);
  ASSERT_GT(b.ball().x(), 52.5);
  b.mode("goal_l");
  b.score(1, 0);
  b.step(2);
  const MatchAnalysis m = b.analyse_it("tackle_goal");
  ASSERT_EQ(m.shots.size(), 1u);
  EXPECT_EQ(m.shots[0].result, ShotResult::kGoal);
  EXPECT_EQ(m.left.shots_scored, 1);
  EXPECT_EQ(m.left.goals, 1);
}

TEST(MatchAnalysis, OffsidePass) {
  LogBuilder b;
  b.step(2);
  b.touch('l', 4, Vec2(2.5, 0.0), 6);
  b.put('l', 11, b.ball());
  b.kick('l', 11, Vec2(0.5, 0.0));  // the offside player's touch: called at once
  b.mode("offside_l");
  b.step(1);
  b.step(3);
  const MatchAnalysis m = b.analyse_it("offside");
  EXPECT_EQ(m.left.offsides, 1);
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(m.passes[0].result, PassResult::kOffside);
  EXPECT_EQ(m.left.passes_completed, 0);
  EXPECT_EQ(m.left.players[10].touches, 0);
}

TEST(MatchAnalysis, RestartNotTakenInTimeIsATimeOut) {
  LogBuilder b;
  b.step(2);
  b.mode("kick_in_r");
  b.step(100);
  b.mode("drop_ball");  // nobody kicked within drop_ball_time
  b.step(1);
  b.mode("free_kick_l");
  b.step(5);
  b.mode("play_on");  // taken
  b.step(3);
  const MatchAnalysis m = b.analyse_it("timeout");
  EXPECT_EQ(m.right.set_play_timeouts, 1);
  EXPECT_EQ(m.left.set_play_timeouts, 0);
}

TEST(MatchAnalysis, HoldersUnpressedAndFreeAttackersNearOurGoal) {
  LogBuilder b;
  b.place_ball(Vec2(-30.0, 10.0));
  b.put('r', 9, Vec2(-30.5, 10.0));  // on the ball in the left's half, nobody of the left near
  b.put('r', 10, Vec2(-40.0, 0.0));  // 12.5 m from the left's goal, marked by left 2
  b.put('r', 11, Vec2(-38.0, -8.0)); // 16.6 m, free
  b.put('r', 7, Vec2(-20.0, 20.0));  // 38 m out: not counted
  b.put('l', 2, Vec2(-41.0, 1.0));
  b.step(4);
  b.put('l', 5, Vec2(-27.0, 10.0));  // now pressed (3 m), and 11 marked too
  b.put('l', 6, Vec2(-37.0, -7.0));
  b.step(4);
  const MatchAnalysis m = b.analyse_it("defending");
  EXPECT_EQ(m.left.holder_cycles, 8);
  EXPECT_EQ(m.left.unpressed_cycles, 4);
  EXPECT_DOUBLE_EQ(m.left.unpressed(), 0.5);
  EXPECT_EQ(m.left.attacker_cycles, 16);  // 10 and 11, 8 cycles
  EXPECT_EQ(m.left.free_attacker_cycles, 4);
  EXPECT_DOUBLE_EQ(m.left.free_attackers(), 0.25);
  EXPECT_EQ(m.right.holder_cycles, 0);  // the left never had the ball
  // A ball 30 m or more from the goal: no attackers counted.
  LogBuilder far;
  far.place_ball(Vec2(-15.0, 10.0));
  far.put('r', 9, Vec2(-15.5, 10.0));
  far.put('r', 10, Vec2(-40.0, 0.0));
  far.step(3);
  const MatchAnalysis f = far.analyse_it("defending_far");
  EXPECT_EQ(f.left.attacker_cycles, 0);
  EXPECT_EQ(f.left.holder_cycles, 3);
}

TEST(MatchAnalysis, TacklesWonAndLost) {
  LogBuilder b;
  b.step(2);
  b.put('r', 7, b.ball());
  b.tackle('r', 7, false, Vec2::Zero());
  b.step(1);
  b.tackle('r', 8, true, Vec2(-1.5, 0.0));
  b.step(3);
  const MatchAnalysis m = b.analyse_it("tackles");
  EXPECT_EQ(m.right.tackles, 2);
  EXPECT_EQ(m.right.tackles_won, 1);
  EXPECT_EQ(m.right.tackles_lost, 1);
  EXPECT_EQ(m.right.players[7].tackles_won, 1);
  EXPECT_EQ(m.right.tackles_kept, 0);  // nobody touched the ball after it
}

TEST(MatchAnalysis, ATackleIsKeptWhenTheNextTouchIsOurs) {
  // Right's 8 wins the ball towards his teammate 6, who kicks it on: kept. Later right's 9 wins
  // it again, but left's 4 touches it next: not kept.
  LogBuilder b;
  b.step(2);
  b.put('r', 8, b.ball() + Vec2(0.8, 0.0));
  b.tackle('r', 8, true, Vec2(-1.5, 0.0));
  b.step(1);
  b.put('r', 6, b.ball() + Vec2(-1.4, 0.0));
  b.step(1);
  b.kick('r', 6, Vec2(-2.0, 0.0));
  b.step(1);
  b.put('r', 9, b.ball() + Vec2(0.8, 0.0));
  b.tackle('r', 9, true, Vec2(1.0, 0.0));
  b.step(1);
  b.put('l', 4, b.ball() + Vec2(1.0, 0.0));
  b.step(1);
  b.kick('l', 4, Vec2(1.0, 0.0));
  b.step(2);
  const MatchAnalysis m = b.analyse_it("tackles_kept");
  EXPECT_EQ(m.right.tackles_won, 2);
  EXPECT_EQ(m.right.tackles_kept, 1);
}

TEST(MatchReport, BadAndTruncatedLogsNameTheLine) {
  LogBuilder b;
  b.step(4);
  std::string text = b.text();
  // Break the third show line.
  std::size_t pos = 0;
  for (int k = 0; k < 3; ++k) pos = text.find("(show ", pos + 1);
  text.insert(pos + 8, "garbage(");
  const auto path = std::filesystem::temp_directory_path() / "parallax_bad.rcg";
  std::ofstream(path) << text;
  const auto log = replay::read_rcg(path.string());
  ASSERT_TRUE(log);
  ASSERT_EQ(log->problems.size(), 1u);
  EXPECT_EQ(log->problems[0].line, 6);  // ULG6, team, playmode, show 1, show 2, show 3
  // The same log cut in the middle of a line, and as a gzip file cut short.
  const std::string good = b.text();
  std::ofstream(path, std::ios::trunc) << good.substr(0, good.size() - 40);
  const auto cut = replay::read_rcg(path.string());
  ASSERT_TRUE(cut);
  ASSERT_FALSE(cut->problems.empty());
  EXPECT_NE(cut->problems.back().what.find("truncated"), std::string::npos);
  const auto gz = std::filesystem::temp_directory_path() / "parallax_cut.rcg.gz";
  {
    gzFile f = gzopen(gz.string().c_str(), "wb");
    for (int k = 0; k < 200; ++k) gzputs(f, good.c_str());
    gzclose(f);
  }
  std::filesystem::resize_file(gz, std::filesystem::file_size(gz) * 2 / 3);
  const auto gcut = replay::read_rcg(gz.string());
  ASSERT_TRUE(gcut);
  EXPECT_FALSE(gcut->problems.empty());
  std::filesystem::remove(path);
  std::filesystem::remove(gz);
}

TEST(MatchReport, MeanAndIntervalOverMatches) {
  const MeanCi one = mean_ci95({3.0});
  EXPECT_DOUBLE_EQ(one.mean, 3.0);
  EXPECT_FALSE(one.ci95);
  const MeanCi four = mean_ci95({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(four.mean, 2.5);
  ASSERT_TRUE(four.ci95);
  EXPECT_NEAR(*four.ci95, 3.182 * std::sqrt(5.0 / 3.0) / 2.0, 1e-9);
}

TEST(MatchReport, JsonHasTheDocumentedFields) {
  LogBuilder b;
  b.step(2);
  b.touch('l', 6, Vec2(2.0, 0.0), 8);
  b.touch('l', 8, Vec2(0.5, 0.0), 3);
  const auto m = b.analyse_it("json");
  const auto j = report_json({m, m}, "Left");
  ASSERT_EQ(j["matches"].size(), 2u);
  const auto& team = j["matches"][0]["teams"]["l"];
  for (const char* f : {"name", "goals", "possession", "passes_attempted", "passes_completed", "shots",
                        "shots_on_target", "dribbles", "tackles_won", "penalty_area_entries", "offsides",
                        "goals_detail"})
    EXPECT_TRUE(team.contains(f)) << f;
  EXPECT_EQ(team["passes_completed"], 1);
  EXPECT_DOUBLE_EQ(j["aggregate"]["Left"]["passes_completed"]["mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["aggregate"]["Left"]["passes_completed"]["ci95"].get<double>(), 0.0);
  EXPECT_TRUE(j["aggregate"].contains("opponents"));
}

// On the recorded matches: the goals the analysis finds are the log's score.
TEST(MatchReport, RecordedMatchesGoalsEqualScore) {
  int seen = 0;
  for (const char* name : {"match-01", "match-04"}) {
    const auto path = test::shared_data_dir() / name / "match.rcg.gz";
    if (!std::filesystem::exists(path)) continue;
    const auto log = replay::read_rcg(path.string());
    ASSERT_TRUE(log);
    EXPECT_TRUE(log->problems.empty());
    const MatchAnalysis m = analyse(*log, name);
    EXPECT_TRUE(m.warnings.empty()) << (m.warnings.empty() ? "" : m.warnings[0]);
    EXPECT_EQ(m.left.goals, m.score_left);
    EXPECT_EQ(m.right.goals, m.score_right);
    // HELIOS base against itself passes well: completion far above a random side's.
    EXPECT_GT(double(m.left.passes_completed) / m.left.passes_attempted, 0.6);
    EXPECT_NEAR(m.left.possession + m.right.possession, 1.0, 0.05);
    ++seen;
  }
  if (seen == 0) GTEST_SKIP() << "no recorded matches in " << test::shared_data_dir();
}

}  // namespace
}  // namespace parallax::analysis
