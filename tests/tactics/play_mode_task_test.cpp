// Each play mode the server names gets its behaviour, from either side; the shoot-out's places
// and kicks in constructed situations.
#include "tactics/play_mode_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/server_messages.h"
#include "tactics/penalty.h"
#include "tactics/team_decision.h"

namespace parallax::tactics {
namespace {

using rcss::Side;

ModeTask task_of(const std::string& name, Side ours) {
  const auto m = rcss::parse_play_mode(name);
  EXPECT_TRUE(m.has_value()) << name;
  return m ? mode_task(*m, ours) : ModeTask::kIdle;
}

TEST(PlayModeTask, EveryServerModeHasItsHandlerForBothSides) {
  struct Case {
    const char* base;
    ModeTask for_l;  // the task of the left team for "<base>_l" (the right team's is the mirror)
  };
  const Case sided[] = {
      {"kick_off", ModeTask::kOurRestart},         {"kick_in", ModeTask::kOurRestart},
      {"free_kick", ModeTask::kOurRestart},        {"corner_kick", ModeTask::kOurRestart},
      {"goal_kick", ModeTask::kOurRestart},        {"indirect_free_kick", ModeTask::kOurRestart},
      {"penalty_kick", ModeTask::kOurRestart},     {"goalie_catch_ball", ModeTask::kOurRestart},
      // Faults name the offender: the ball is the other side's.
      {"offside", ModeTask::kTheirRestart},        {"foul_charge", ModeTask::kTheirRestart},
      {"foul_push", ModeTask::kTheirRestart},      {"foul_multiple_attack", ModeTask::kTheirRestart},
      {"foul_ballout", ModeTask::kTheirRestart},   {"back_pass", ModeTask::kTheirRestart},
      {"free_kick_fault", ModeTask::kTheirRestart}, {"catch_fault", ModeTask::kTheirRestart},
      {"illegal_defense", ModeTask::kTheirRestart},
      {"penalty_setup", ModeTask::kPenaltyOurs},   {"penalty_ready", ModeTask::kPenaltyOurs},
      {"penalty_taken", ModeTask::kPenaltyOurs},   {"penalty_miss", ModeTask::kPenaltyBetween},
      {"penalty_score", ModeTask::kPenaltyBetween}, {"goal", ModeTask::kKickOffPlaces},
  };
  auto mirror = [](ModeTask t) {
    switch (t) {
      case ModeTask::kOurRestart: return ModeTask::kTheirRestart;
      case ModeTask::kTheirRestart: return ModeTask::kOurRestart;
      case ModeTask::kPenaltyOurs: return ModeTask::kPenaltyTheirs;
      default: return t;
    }
  };
  for (const auto& c : sided) {
    const std::string l = std::string(c.base) + "_l", r = std::string(c.base) + "_r";
    EXPECT_EQ(task_of(l, Side::kLeft), c.for_l) << l;
    EXPECT_EQ(task_of(l, Side::kRight), mirror(c.for_l)) << l << " for the right team";
    EXPECT_EQ(task_of(r, Side::kRight), c.for_l) << r;
    EXPECT_EQ(task_of(r, Side::kLeft), mirror(c.for_l)) << r << " for the left team";
  }
  for (Side s : {Side::kLeft, Side::kRight}) {
    EXPECT_EQ(task_of("before_kick_off", s), ModeTask::kKickOffPlaces);
    EXPECT_EQ(task_of("first_half_over", s), ModeTask::kKickOffPlaces);
    EXPECT_EQ(task_of("play_on", s), ModeTask::kPlay);
    EXPECT_EQ(task_of("drop_ball", s), ModeTask::kPlay);
    EXPECT_EQ(task_of("pause", s), ModeTask::kPlay);
    EXPECT_EQ(task_of("human_judge", s), ModeTask::kPlay);
    EXPECT_EQ(task_of("time_over", s), ModeTask::kIdle);
  }
  // A restart of ours is a set play in the game state too (the taker lock depends on it).
  for (const char* name : {"foul_multiple_attack_r", "foul_ballout_r", "penalty_kick_l", "back_pass_r"})
    EXPECT_TRUE(rcss::parse_play_mode(name)->is_set_play_for(Side::kLeft)) << name;
}

TEST(Penalty, TakersComeRoundInOrderAndEveryoneHasACircleSpot) {
  std::set<int> first_eleven;
  for (int n = 1; n <= 11; ++n) first_eleven.insert(penalty_taker(n));
  EXPECT_EQ(first_eleven.size(), 11u);
  EXPECT_EQ(penalty_taker(12), penalty_taker(1));
  EXPECT_EQ(penalty_taker(11), 1) << "the goalie last";
  for (int u = 2; u <= 11; ++u) EXPECT_LT(penalty_circle_spot(u).norm(), 9.15 - 0.3 - 1.0);
}

// A player at `me` facing +x sees the ball at `ball`, in play mode `mode`.
world::WorldModel scene(int unum, bool goalie, const std::string& mode, const geom::Vec2& me, const geom::Vec2& ball) {
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(goalie);
  wm.on_message(test::parse("(init l " + std::to_string(unum) + " " + mode + ")"));
  wm.on_message(test::parse(test::sb(1)));
  wm.on_message(test::parse(test::make_see(1, me, 0.0, ball)));
  return wm;
}

TEST(Penalty, OurTakerShootsAtTheGoalNearTheBallOthersWaitInTheCircle) {
  // The shoot-out at their goal (+x in our frame): the taker at the ball kicks it towards the goal.
  const geom::Vec2 spot(42.5, 0.0);
  auto wm = scene(10, false, "penalty_ready_l", spot - geom::Vec2(0.6, 0.0), spot);
  ASSERT_TRUE(wm.ball_kickable());
  auto cmd = penalty_play(wm, true, 10);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->kind, rcss::CommandKind::kKick) << cmd->text;
  // Another of ours, far from the circle, walks towards it (turns or dashes, no kick).
  auto other = scene(4, false, "penalty_ready_l", geom::Vec2(30.0, -20.0), spot);
  cmd = penalty_play(other, true, 10);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NE(cmd->kind, rcss::CommandKind::kKick);
  // Through the decision: the first setup of ours makes player 10 the taker.
  TeamDecision d(FormationSet::builtin());
  auto taker = scene(10, false, "penalty_setup_l", spot - geom::Vec2(3.0, 0.0), spot);
  const auto cmds = d.decide(taker);
  ASSERT_FALSE(cmds.empty());
  EXPECT_NE(cmds.front().kind, rcss::CommandKind::kMove);
}

TEST(Penalty, OurGoalieDefendsBetweenThePostsAndCatchesInReach) {
  // Their kick at our goal (-x): before the kick he goes to the line between the posts.
  const geom::Vec2 spot(-42.5, 0.0);
  auto wm = scene(1, true, "penalty_ready_r", geom::Vec2(-40.0, 10.0), spot);
  auto cmd = penalty_play(wm, false, 0);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_TRUE(cmd->kind == rcss::CommandKind::kTurn || cmd->kind == rcss::CommandKind::kDash) << cmd->text;
  // After the kick with the ball in reach inside the area: catch.
  const geom::Vec2 me(-51.0, 1.0);
  auto near = scene(1, true, "penalty_taken_r", me, me + geom::Vec2(0.8, 0.1));
  cmd = penalty_play(near, false, 0);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->kind, rcss::CommandKind::kCatch) << cmd->text;
}

}  // namespace
}  // namespace parallax::tactics
