// Defending without the ball in constructed situations: who presses and covers, the defensive
// line, and where each task sends a player.
#include "tactics/defence.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tactics/goalie_geometry.h"

namespace parallax::tactics {
namespace {

const Vec2 kOurGoal(-52.5, 0.0);

TEST(PressPlan, GoalSidePlayerPressesInFrontOfTheDribbleTheSameForEveryOrder) {
  const Vec2 holder(-20.0, 5.0);
  // 4 is nearest but behind the holder (further from our goal); 3 is goal-side.
  std::vector<std::pair<int, Vec2>> ours{{2, Vec2(-35.0, -10.0)}, {3, Vec2(-27.0, 4.0)},
                                         {4, Vec2(-16.0, 5.5)}, {6, Vec2(-30.0, 12.0)}};
  const PressPlan plan = plan_press(ours, holder, 2);
  EXPECT_EQ(plan.presser, 3);
  EXPECT_NE(plan.cover, 0);
  EXPECT_NE(plan.cover, 3);
  std::reverse(ours.begin(), ours.end());
  const PressPlan again = plan_press(ours, holder, 2);
  EXPECT_EQ(again.presser, plan.presser);
  EXPECT_EQ(again.cover, plan.cover);
  // The press point lies between the holder and our goal, and the cover behind it.
  EXPECT_LT(plan.press_point.x(), holder.x());
  EXPECT_LT(geom::dist(plan.press_point, kOurGoal), geom::dist(holder, kOurGoal));
  EXPECT_LT(geom::dist(plan.cover_point, kOurGoal), geom::dist(plan.press_point, kOurGoal));
  // A player chasing from behind meets the run later than one waiting in front of it.
  EXPECT_GT(press_lookahead(Vec2(-16.0, 5.5), holder, 2, nullptr), press_lookahead(Vec2(-27.0, 4.0), holder, 2, nullptr));
}

TEST(PressPlan, AWingerRacingDownTheLineIsMetByTheBackLevelWithHim) {
  // A winger dashing along our touch line (1.1 m a cycle as seen, about 0.9 as he kicks and
  // runs): back 5 level with him 4 m inside meets him on his run; midfielder 8 chases 15 m
  // behind and never gets there. 5 presses, towards a point on the winger's run, even against
  // last cycle's plan giving the task to 8.
  const Vec2 holder(-17.0, 27.0);
  const Vec2 run(-1.1, 0.0);
  const std::vector<std::pair<int, Vec2>> ours{{5, Vec2(-15.6, 25.4)}, {8, Vec2(-2.0, 15.0)}};
  Vec2 spot;
  const int k5 = press_lookahead(Vec2(-15.6, 25.4), holder, 0, &spot, run);
  EXPECT_LE(k5, 30);  // within the lookahead (planned at 1.0 m a cycle: never)
  EXPECT_GT(press_lookahead(Vec2(-2.0, 15.0), holder, 0, nullptr, run), k5 + 10);
  PressPlan before;
  before.presser = 8;
  const PressPlan plan = plan_press(ours, holder, 0, before, run);
  EXPECT_EQ(plan.presser, 5);
  EXPECT_LT(plan.press_point.x(), holder.x() - 5.0);
  // Standing still, the same holder is pressed from goal-side as before (no meeting).
  Vec2 still_spot;
  press_lookahead(Vec2(-15.6, 25.4), holder, 0, &still_spot);
  EXPECT_LT(geom::dist(still_spot, kOurGoal), geom::dist(holder, kOurGoal));
}

TEST(PressPlan, LastCyclesPresserKeepsTheTaskUnlessClearlySlower) {
  const Vec2 holder(-20.0, 5.0);
  const std::vector<std::pair<int, Vec2>> ours{{3, Vec2(-27.0, 4.0)}, {5, Vec2(-28.0, 7.0)}, {2, Vec2(-40.0, -12.0)}};
  const PressPlan fresh = plan_press(ours, holder, 2);
  ASSERT_EQ(fresh.presser, 3);
  const int k3 = press_lookahead(Vec2(-27.0, 4.0), holder, 2, nullptr);
  const int k5 = press_lookahead(Vec2(-28.0, 7.0), holder, 2, nullptr);
  ASSERT_LE(k5 - k3, 2);  // 5 is about as fast
  PressPlan before;
  before.presser = 5;
  before.cover = 3;
  EXPECT_EQ(plan_press(ours, holder, 2, before).presser, 5);
  EXPECT_EQ(plan_press(ours, holder, 2, before).cover, 3);
  // A presser far behind the play gives the task up.
  before.presser = 2;
  EXPECT_NE(plan_press(ours, holder, 2, before).presser, 2);
}

TEST(PressPlan, WithTheHolderOutWideNearOurGoalTheCentreBacksKeepTheBox) {
  // A winger at our byline; centre back 3 is the nearest, side back 4 a little farther.
  const Vec2 holder(-49.0, 20.0);
  const std::vector<std::pair<int, Vec2>> ours{{3, Vec2(-47.0, 12.0)}, {4, Vec2(-42.0, 25.0)},
                                               {2, Vec2(-46.0, 2.0)}, {7, Vec2(-38.0, 16.0)}};
  const std::vector<int> centre_backs{2, 3};
  ASSERT_TRUE(wide_near_goal(holder));
  ASSERT_EQ(plan_press(ours, holder, 2).presser, 3);  // without the rule the centre back goes
  const PressPlan plan = plan_press(ours, holder, 2, {}, Vec2::Zero(), centre_backs);
  EXPECT_TRUE(plan.presser == 4 || plan.presser == 7) << plan.presser;
  EXPECT_NE(plan.cover, 2);
  EXPECT_NE(plan.cover, 3);
  // In front of goal the nearest presses, centre back or not.
  const Vec2 central(-40.0, 5.0);
  ASSERT_FALSE(wide_near_goal(central));
  const std::vector<std::pair<int, Vec2>> near{{3, Vec2(-44.0, 4.0)}, {4, Vec2(-36.0, 20.0)}, {7, Vec2(-32.0, 12.0)}};
  EXPECT_EQ(plan_press(near, central, 2, {}, Vec2::Zero(), centre_backs).presser, 3);
  // With only centre backs left, one still presses.
  const std::vector<std::pair<int, Vec2>> alone{{3, Vec2(-47.0, 12.0)}, {2, Vec2(-46.0, 2.0)}, {4, Vec2(-20.0, 25.0)}};
  const PressPlan last = plan_press(alone, holder, 2, {}, Vec2::Zero(), centre_backs);
  EXPECT_EQ(last.presser, 4);
  EXPECT_EQ(last.cover, 3);
}

TEST(PressPlan, AMovingHolderIsMetOnHisOwnRun) {
  // A winger running down the touch line (0.8 m a cycle along -x at y = -25), not at our goal.
  const Vec2 holder(-20.0, -25.0), run(-0.8, 0.0);
  const Vec2 on_his_run(-32.0, -25.0);  // a defender 12 m ahead of him on that line
  Vec2 spot_run, spot_goal;
  const int k_run = press_lookahead(on_his_run, holder, 0, &spot_run, run);
  const int k_goal = press_lookahead(on_his_run, holder, 0, &spot_goal);
  // Head-on they meet after about 12 m / 1.7 m a cycle; a run at goal (along the post bisector)
  // would take the holder away from him, and the meeting later.
  EXPECT_LE(k_run, 9);
  EXPECT_GT(k_goal, k_run);
  EXPECT_NEAR(spot_run.y(), -25.0, 1.0);
  EXPECT_GT(spot_goal.y(), -22.0);
  EXPECT_LT(spot_run.x(), holder.x());
  EXPECT_GT(spot_run.x(), on_his_run.x());  // he runs to meet him, not to wait deep
  // At his own pace: from 2 m behind him a fast dribbler is caught later than a slow one.
  const Vec2 behind(-18.0, -23.0);
  EXPECT_GT(press_lookahead(behind, holder, 0, nullptr, Vec2(-1.0, 0.0)),
            press_lookahead(behind, holder, 0, nullptr, Vec2(-0.75, 0.0)) + 3);
  // The run is cut at our goal line.
  Vec2 deep;
  press_lookahead(Vec2(20.0, -25.0), Vec2(-50.0, -25.0), 0, &deep, run);
  EXPECT_GE(deep.x(), -52.5);
  // Slower than 0.3 m a cycle he is taken to dribble at our goal as before.
  Vec2 slow;
  EXPECT_EQ(press_lookahead(on_his_run, holder, 0, &slow, Vec2(-0.2, 0.2)), k_goal);
  EXPECT_EQ(slow, spot_goal);
}

TEST(DefenceLine, DropsWithTheBallAndForRunnersButNotIntoTheGoalArea) {
  const double far_ball = defence_line(Vec2(20.0, 0.0), 52.5, -20.0);
  const double near_ball = defence_line(Vec2(-30.0, 0.0), 52.5, -20.0);
  EXPECT_DOUBLE_EQ(far_ball, -20.0);  // the formation line when the ball is far
  EXPECT_LT(near_ball, -30.0);        // goal-side of the ball
  EXPECT_LT(defence_line(Vec2(20.0, 0.0), -28.0, -20.0), -28.0);  // behind a runner
  EXPECT_GE(defence_line(Vec2(-50.0, 0.0), -51.0, -20.0), -45.5);  // not in the goal area
  EXPECT_GE(defence_line(Vec2(-43.0, 20.0), 52.5, -40.0), -45.5);  // wide, not yet by the line
}

TEST(DefenceLine, WithTheBallOutWideByOurGoalLineTheLineStandsOnTheGoalAreasFront) {
  // Their winger at our byline: the line drops to the goal area's front, where his pull-back
  // goes (a ball in front of goal keeps it out).
  const Vec2 ball(-49.0, 20.0);
  const double line = defence_line(ball, 52.5, -40.0);
  EXPECT_DOUBLE_EQ(line, -49.0);
  Situation s;
  s.defence_line_x = line;
  const DefenceTarget t = defence_target(s, 2, Role::kDefender, Vec2(-48.0, 4.0), ball, -1);
  EXPECT_EQ(t.task, DefenceTask::kLine);
  EXPECT_TRUE(in_our_goal_area(t.pos, 0.0));
  EXPECT_DOUBLE_EQ(t.pos.x(), -49.0);
  // With the line in front of the goal area, a home inside it is kept out of it.
  s.defence_line_x = -45.5;
  EXPECT_FALSE(in_our_goal_area(defence_target(s, 2, Role::kDefender, Vec2(-48.0, 4.0), ball, -1).pos, 0.0));
}

TEST(FarSide, TheBallOutWideInOurThirdGivesTheOtherSide) {
  EXPECT_EQ(far_side_of(Vec2(-48.0, -16.0)), 1);
  EXPECT_EQ(far_side_of(Vec2(-35.0, 20.0)), -1);
  EXPECT_EQ(far_side_of(Vec2(-45.0, 3.0)), 0);   // in front of goal
  EXPECT_EQ(far_side_of(Vec2(-20.0, -25.0)), 0);  // out of our third
}

Situation defending(const Vec2& holder) {
  Situation s;
  s.they_win_ball = true;
  s.their_cycles = 2;
  s.holder = holder;
  s.press_point = blocking_point(holder, kOurGoal, 1.0);
  s.cover_point = blocking_point(holder, kOurGoal, 6.0);
  s.presser = 3;
  s.cover = 6;
  s.defence_line_x = -38.0;
  Assignment a;
  a.marker_unum = 2;
  a.spot = Vec2(-49.0, 2.0);  // a mark spot inside our goal area
  s.marks.push_back(a);
  return s;
}

TEST(DefenceTarget, EachTaskItsPlace) {
  const Vec2 holder(-30.0, 10.0);
  const Situation s = defending(holder);
  const DefenceTarget press = defence_target(s, 3, Role::kDefender, Vec2(-35, 5), holder, 6);
  EXPECT_EQ(press.task, DefenceTask::kPress);
  EXPECT_EQ(press.pos, s.press_point);
  EXPECT_FALSE(press.take_ball);  // 6 cycles against his 2: block, do not chase
  EXPECT_TRUE(defence_target(s, 3, Role::kDefender, Vec2(-35, 5), holder, 3).take_ball);
  EXPECT_EQ(defence_target(s, 6, Role::kMidfielder, Vec2(-20, 0), holder, 9).task, DefenceTask::kCover);
  const DefenceTarget mark = defence_target(s, 2, Role::kDefender, Vec2(-40, -5), holder, 9);
  EXPECT_EQ(mark.task, DefenceTask::kMark);
  EXPECT_FALSE(in_our_goal_area(mark.pos, 0.0));  // nobody but the goalie defends in there
  // Goal-side of him already (a lookahead of 2 or less): the presser goes at the ball.
  Situation near = s;
  near.press_cycles = 2;
  EXPECT_EQ(defence_target(near, 3, Role::kDefender, Vec2(-35, 5), holder, 6).pos, holder);
  near.press_cycles = 3;
  EXPECT_EQ(defence_target(near, 3, Role::kDefender, Vec2(-35, 5), holder, 6).pos, s.press_point);
  const DefenceTarget line = defence_target(s, 4, Role::kDefender, Vec2(-30, -15), holder, 9);
  EXPECT_EQ(line.task, DefenceTask::kLine);
  EXPECT_DOUBLE_EQ(line.pos.x(), -38.0);
}

TEST(DefenceTarget, AFarSideKeeperHoldsTheLineOnHisSide) {
  // Ball at our left byline: our right centre back's line spot would be squeezed across the
  // middle; as the far side's keeper he stays at the far post at least.
  const Vec2 ball(-49.0, -18.0);
  Situation s;
  s.defence_line_x = -45.0;
  s.far_side = 1;
  s.far_keepers = {3, 5};
  const DefenceTarget keep = defence_target(s, 3, Role::kDefender, Vec2(-44.0, 1.0), ball, -1);
  EXPECT_EQ(keep.task, DefenceTask::kLine);
  EXPECT_GE(keep.pos.y(), 3.0);
  // Our left centre back, on the ball's side, is squeezed towards it as before.
  const DefenceTarget near = defence_target(s, 2, Role::kDefender, Vec2(-44.0, -10.0), ball, -1);
  EXPECT_LT(near.pos.y(), -10.0);
}

TEST(DefenceTarget, OnlyThePressAndRealRunsGoAtFullEffort) {
  DefenceTarget t;
  t.task = DefenceTask::kMark;
  t.urgent = true;
  t.pos = Vec2(-40.0, 5.0);
  EXPECT_FALSE(run_hard(t, Vec2(-40.0, 3.5)));  // a step sideways along with his man
  EXPECT_FALSE(run_hard(t, Vec2(-41.0, 6.0)));  // a step out
  EXPECT_TRUE(run_hard(t, Vec2(-38.0, 5.0)));   // 2 m to get back towards our goal
  EXPECT_TRUE(run_hard(t, Vec2(-40.0, 9.0)));   // 4 m behind his man
  t.urgent = false;
  EXPECT_FALSE(run_hard(t, Vec2(-30.0, 9.0)));  // not urgent at all: never
  t.urgent = true;
  t.task = DefenceTask::kPress;
  EXPECT_TRUE(run_hard(t, Vec2(-40.0, 5.5)));   // the press is run hard to the last step
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

// At their restart a marker goes to his mark; at a kick-in or corner (no offside: the man behind
// our line is onside) the cover does too, while the presser keeps to the taker.
TEST(SetPlayMarks, TheCoverMarksWhereThereIsNoOffside) {
  EXPECT_TRUE(set_play_marks(DefenceTask::kMark, false));
  EXPECT_TRUE(set_play_marks(DefenceTask::kMark, true));
  EXPECT_FALSE(set_play_marks(DefenceTask::kCover, false));
  EXPECT_TRUE(set_play_marks(DefenceTask::kCover, true));
  EXPECT_FALSE(set_play_marks(DefenceTask::kPress, true));
  EXPECT_FALSE(set_play_marks(DefenceTask::kLine, true));
}

}  // namespace
}  // namespace parallax::tactics
