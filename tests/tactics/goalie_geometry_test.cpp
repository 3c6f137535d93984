// Goalie geometry: shot prediction against a hand-stepped ball, save plans against the reach
// model, the catch rules and probability against the server's rule, the guard and blocking points.
#include "tactics/goalie_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/ball_model.h"
#include "physics/reach.h"

namespace parallax::tactics {
namespace {

using physics::PlayerState;

const rcss::ServerParams kSp;

TEST(GoalieShot, CrossesBetweenThePostsAtTheSteppedCycle) {
  const Vec2 pos(-36.0, 4.0), vel(-2.6, -0.3);
  const auto shot = predict_shot(kSp, pos, vel);
  ASSERT_TRUE(shot.has_value());
  // Step by hand: pos += vel, vel *= decay, until over the line (x < -52.5 - ball_size).
  Vec2 p = pos, v = vel, prev = pos;
  int cycle = 0;
  while (p.x() >= -52.5 - kSp.ball_size) {
    prev = p;
    p += v;
    v *= kSp.ball_decay;
    ++cycle;
    ASSERT_LT(cycle, 100);
    ASSERT_LT(static_cast<std::size_t>(cycle), shot->path.size());
    EXPECT_NEAR((shot->path[static_cast<std::size_t>(cycle)] - p).norm(), 0.0, 1e-9);
  }
  EXPECT_EQ(shot->cycle, cycle);
  ASSERT_EQ(shot->path.size(), static_cast<std::size_t>(cycle) + 1);
  const double y = prev.y() + (-52.5 - prev.x()) / (p.x() - prev.x()) * (p.y() - prev.y());
  EXPECT_NEAR(shot->point.x(), -52.5, 1e-12);
  EXPECT_NEAR(shot->point.y(), y, 1e-9);
  EXPECT_LE(std::fabs(shot->point.y()), 7.01);
}

TEST(GoalieShot, WideSlowAndOutgoingBallsAreNoShot) {
  EXPECT_FALSE(predict_shot(kSp, Vec2(-36, 4), Vec2(-2.6, 1.0)).has_value());   // wide of the post
  EXPECT_FALSE(predict_shot(kSp, Vec2(-40, 0), Vec2(-0.5, 0.0)).has_value());   // stops short
  EXPECT_FALSE(predict_shot(kSp, Vec2(-40, 0), Vec2(1.0, 0.0)).has_value());    // going away
  EXPECT_FALSE(predict_shot(kSp, Vec2(-45, 30), Vec2(-0.5, 2.5)).has_value());  // out at the side
  // Just inside the post (plus the ball's size) counts.
  EXPECT_TRUE(predict_shot(kSp, Vec2(-42.5, 7.05), Vec2(-2.0, 0.0)).has_value());
  EXPECT_FALSE(predict_shot(kSp, Vec2(-42.5, 7.2), Vec2(-2.0, 0.0)).has_value());
}

PlayerState goalie_at(const Vec2& pos, double body = 0.0) {
  PlayerState s;
  s.pos = pos;
  s.body = body;
  return s;
}

TEST(GoalieSave, NearThePathHeMeetsTheBallOnIt) {
  const rcss::PlayerType type = rcss::default_player_type(kSp);
  const auto shot = predict_shot(kSp, Vec2(-36, 8), Vec2(-2.5, -0.9));
  ASSERT_TRUE(shot.has_value());
  const PlayerState g = goalie_at(Vec2(-49.5, -1.5), 0.0);
  const auto save = plan_save(kSp, type, g, *shot);
  ASSERT_TRUE(save.has_value());
  EXPECT_TRUE(save->catch_ball);
  EXPECT_GE(save->catch_probability, 0.9);
  EXPECT_LT(save->cycle, shot->cycle);
  ASSERT_GE(save->cycle, 0);
  EXPECT_EQ(save->target, shot->path[static_cast<std::size_t>(save->cycle)]);
  // He cannot be there faster than the reach model says.
  physics::ReachOptions ro;
  ro.tolerance = catch_radius(kSp, type, 0.9) - 0.1;
  const auto reach = physics::plan_reach(kSp, type, g, save->target, ro);
  ASSERT_GE(reach.cycles, 0);
  EXPECT_GE(save->cycle, reach.cycles);
  // A ball at his feet is met at once; just outside the penalty area only by a kick.
  const auto at_feet = plan_save(kSp, type, goalie_at(Vec2(-36.5, 7.8)), *shot);
  ASSERT_TRUE(at_feet.has_value());
  EXPECT_EQ(at_feet->cycle, 0);
  EXPECT_FALSE(at_feet->catch_ball);
  EXPECT_EQ(at_feet->first.action, physics::BodyAction::kNone);
}

// A goalie standing across the goal steps sideways onto a shot at the far side: the plan meets
// the ball near his own line with a dash, not by turning towards the ball's early positions.
TEST(GoalieSave, SidewaysGoalieMeetsTheShotNearHisLineWithoutTurning) {
  const rcss::PlayerType type = rcss::default_player_type(kSp);
  const Vec2 from(-40.3, 0.66);
  const auto shot = predict_shot(kSp, from, (Vec2(-52.5, 4.5) - from).normalized() * 2.9);
  ASSERT_TRUE(shot.has_value());
  const PlayerState g = goalie_at(Vec2(-49.5, 0.3), 90.0);
  const auto save = plan_save(kSp, type, g, *shot);
  ASSERT_TRUE(save.has_value());
  EXPECT_TRUE(save->catch_ball);
  EXPECT_LT(std::fabs(save->target.x() - g.pos.x()), 1.5);  // the path where it passes him
  EXPECT_EQ(save->first.action, physics::BodyAction::kDash);
}

TEST(GoalieSave, KickAwayOnlyWhenCatchingIsNotAllowed) {
  const rcss::PlayerType type = rcss::default_player_type(kSp);
  const auto shot = predict_shot(kSp, Vec2(-36, 8), Vec2(-2.5, -0.9));
  ASSERT_TRUE(shot.has_value());
  SaveOptions opt;
  opt.may_catch = false;
  const auto save = plan_save(kSp, type, goalie_at(Vec2(-49.5, -1.5)), *shot, opt);
  ASSERT_TRUE(save.has_value());
  EXPECT_FALSE(save->catch_ball);
  EXPECT_EQ(save->target, shot->path[static_cast<std::size_t>(save->cycle)]);
}

TEST(GoalieSave, TooFarAwayGetsNone) {
  const rcss::PlayerType type = rcss::default_player_type(kSp);
  const auto shot = predict_shot(kSp, Vec2(-36, 8), Vec2(-2.5, -0.9));
  ASSERT_TRUE(shot.has_value());
  EXPECT_FALSE(plan_save(kSp, type, goalie_at(Vec2(-20, -10)), *shot).has_value());
}

TEST(GoalieCatch, RulesRefuseOutsideBanAndBackPass) {
  CatchSituation ok;
  ok.play_on = true;
  ok.ball = Vec2(-45, 5);
  ok.last_kicker = Kicker::kOpponent;
  EXPECT_TRUE(catch_allowed(kSp, ok));

  auto s = ok;
  s.ball = Vec2(-34, 5);  // outside the area
  EXPECT_FALSE(catch_allowed(kSp, s));
  s.ball = Vec2(-36.1, 0);  // on the line, inside the margin
  EXPECT_FALSE(catch_allowed(kSp, s));
  EXPECT_TRUE(catch_allowed(kSp, s, 0.0));
  s = ok;
  s.play_on = false;
  EXPECT_FALSE(catch_allowed(kSp, s));
  s = ok;
  s.cycles_since_catch = kSp.catch_ban_cycle - 1;
  EXPECT_FALSE(catch_allowed(kSp, s));
  s.cycles_since_catch = kSp.catch_ban_cycle;
  EXPECT_TRUE(catch_allowed(kSp, s));
  s = ok;
  s.last_kicker = Kicker::kTeammate;  // back pass
  EXPECT_FALSE(catch_allowed(kSp, s));
  s.last_kicker = Kicker::kSelf;  // his own kick after a teammate's, or after nobody's
  s.kicker_before_last = Kicker::kTeammate;
  EXPECT_FALSE(catch_allowed(kSp, s));
  s.kicker_before_last = Kicker::kOpponent;
  EXPECT_TRUE(catch_allowed(kSp, s));
  s.kicker_before_last = Kicker::kBoth;  // his kick after both teams' touch: the server
  EXPECT_FALSE(catch_allowed(kSp, s));   // forgot the opponent, so this is a back pass
  s.last_kicker = Kicker::kBoth;  // both teams at the ball, no kicker remembered: legal
  EXPECT_TRUE(catch_allowed(kSp, s));
  s.last_kicker = Kicker::kNone;
  EXPECT_TRUE(catch_allowed(kSp, s));
  rcss::ServerParams no_back = kSp;
  no_back.back_passes = false;
  s.last_kicker = Kicker::kTeammate;
  EXPECT_TRUE(catch_allowed(no_back, s));
}

TEST(GoalieCatch, ProbabilityIsOneInsideTheReliableAreaAndFallsOutside) {
  rcss::PlayerType type = rcss::default_player_type(kSp);
  type.catchable_area_l_stretch = 1.3;  // l_min 0.84, l_max 1.56
  const Vec2 g(-50, 0);
  EXPECT_DOUBLE_EQ(catch_probability(kSp, type, g, 0.0, g + Vec2(0.8, 0.0)), 1.0);
  EXPECT_DOUBLE_EQ(catch_probability(kSp, type, g, 0.0, g + Vec2(0.0, 0.9)), 1.0);  // dir 90
  // Using the width: a ball at hypot(l_min, w/2) is still reliable.
  EXPECT_NEAR(catch_probability(kSp, type, g, 0.0, g + geom::polar(std::hypot(0.84, 0.5) - 1e-6, 30)),
              1.0, 1e-6);
  double last = 1.0;
  for (double d : {1.0, 1.2, 1.4, 1.6}) {
    const double p = catch_probability(kSp, type, g, 0.0, g + Vec2(d, 0.0));
    EXPECT_LT(p, last) << d;
    EXPECT_GT(p, 0.0) << d;
    last = p;
  }
  EXPECT_EQ(catch_probability(kSp, type, g, 0.0, g + Vec2(1.7, 0.0)), 0.0);
  EXPECT_EQ(catch_probability(kSp, type, g, 0.0, g + Vec2(-1.0, 0.0)), 0.0);  // behind him
  EXPECT_NEAR(catch_radius(kSp, type, 0.0), std::hypot(1.56, 0.5), 1e-12);
  EXPECT_NEAR(catch_radius(kSp, type, 1.0), std::hypot(0.84, 0.5), 1e-12);
}

TEST(GoalieCatch, BestDirectionMatchesTheServersRule) {
  for (double stretch : {1.0, 1.15, 1.3}) {
    rcss::PlayerType type = rcss::default_player_type(kSp);
    type.catchable_area_l_stretch = stretch;
    PlayerState g = goalie_at(Vec2(-48, 3), 25.0);
    for (double d = 0.1; d < 1.9; d += 0.15) {
      for (double a = -180.0; a < 180.0; a += 7.5) {
        const Vec2 ball = g.pos + geom::polar(d, a);
        const CatchChance best = best_catch(kSp, type, g.pos, g.body, ball);
        double grid = 0.0;
        for (double dir = -90.0; dir <= 90.0; dir += 0.5)
          grid = std::max(grid, physics::catch_probability(kSp, type, g, ball, dir));
        EXPECT_GE(best.probability + 1e-9, grid) << stretch << " " << d << " " << a;
        EXPECT_NEAR(physics::catch_probability(kSp, type, g, ball, best.dir), best.probability, 1e-6)
            << stretch << " " << d << " " << a;
      }
    }
  }
}

// The angle at `ball` between the directions to a and b.
double angle_at(const Vec2& ball, const Vec2& a, const Vec2& b) {
  return std::fabs(geom::angle_diff_deg(geom::dir_deg(a - ball), geom::dir_deg(b - ball)));
}

TEST(GoalieGuard, OnThePostBisectorWithinTheLimits) {
  const Vec2 lower(-52.5, -7.01), upper(-52.5, 7.01);
  for (const Vec2& ball : {Vec2(-30, 0), Vec2(-20, 15), Vec2(-40, -10), Vec2(0, 20), Vec2(-45, 5)}) {
    const Vec2 g = goalie_guard_point(ball);
    EXPECT_NEAR(angle_at(ball, lower, g), angle_at(ball, g, upper), 1e-6) << ball.transpose();
    const Vec2 foot = posts_bisector_point(ball);
    EXPECT_LE(std::fabs(foot.y()), 7.01);
    const double depth = geom::dist(g, foot);
    EXPECT_LE(depth, 6.0 + 1e-9);
    EXPECT_LE(depth, geom::dist(ball, foot) / 3.0 + 1e-9);
    EXPECT_GE(g.x(), -52.0 - 1e-9);
  }
  // Not simply on the line to the goal centre: for a ball off centre the bisector meets the
  // line nearer the near post.
  EXPECT_GT(posts_bisector_point(Vec2(-40, 15)).y(), 0.5);
  // Deeper for a far central ball than for a close wide one.
  const Vec2 far = goalie_guard_point(Vec2(-25, 0));
  const Vec2 wide = goalie_guard_point(Vec2(-48, 16));
  EXPECT_GT(far.x() + 52.5, 3.0);
  EXPECT_LT(wide.x() + 52.5, 1.5);
  EXPECT_LT(wide.x(), far.x());
  EXPECT_GE(wide.x(), -52.0 - 1e-9);
  // A close central ball: depth at most a third of its distance.
  const Vec2 close = goalie_guard_point(Vec2(-49, 0));
  EXPECT_LE(close.x() + 52.5, 3.5 / 3.0 + 1e-9);
  EXPECT_GE(close.x(), -52.0 - 1e-9);
}

TEST(GoalieBlocking, PointLiesBetweenHolderAndGoal) {
  const Vec2 goal(-52.5, 0);
  for (const Vec2& holder : {Vec2(-30, 10), Vec2(-20, -5), Vec2(-40, 25)}) {
    const Vec2 b = blocking_point(holder, goal, 3.0);
    EXPECT_NEAR(geom::dist(holder, b), 3.0, 1e-9);
    EXPECT_NEAR(geom::dist(holder, b) + geom::dist(b, goal), geom::dist(holder, goal), 1e-9);
  }
  // Beyond the goal: clamped to the segment and out of the goal area, still on the segment.
  const Vec2 h(-44, 3);
  const Vec2 b = blocking_point(h, goal, 20.0);
  EXPECT_FALSE(in_our_goal_area(b));
  EXPECT_NEAR(geom::dist(h, b) + geom::dist(b, goal), geom::dist(h, goal), 1e-9);
  // With the bisector point as the goal, too.
  const Vec2 foot = posts_bisector_point(Vec2(-30, 15));
  const Vec2 bb = blocking_point(Vec2(-30, 15), foot, 4.0);
  EXPECT_NEAR(geom::dist(Vec2(-30, 15), bb) + geom::dist(bb, foot), geom::dist(Vec2(-30, 15), foot), 1e-9);
  // A holder inside the goal area: pushed out.
  EXPECT_FALSE(in_our_goal_area(blocking_point(Vec2(-50, 1), goal, 1.0)));
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

// Within the reliable length the catch aims straight at the ball: the ball then lies in the
// middle of the catch rectangle, not at its edge where a few centimetres of error lose it
// (seen in a match: the edge choice missed a ball 1.14 m away).
TEST(GoalieCatch, AimsAtTheBallWhenItIsWithinTheReliableLength) {
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  const Vec2 goalie(-49.42, -1.40), ball(-49.74, -2.49);
  const double body = -83.0;
  const CatchChance c = best_catch(sp, type, goalie, body, ball);
  EXPECT_DOUBLE_EQ(c.probability, sp.catch_probability);
  const double to_ball = geom::angle_diff_deg(geom::dir_deg(ball - goalie), body);
  EXPECT_NEAR(c.dir, to_ball, 0.5);
  // In the catch frame the ball lies near the middle of the 1 m wide rectangle.
  const Vec2 rel = ball - goalie;
  const double a = (body + c.dir) * geom::kDeg2Rad;
  const double lateral = -rel.x() * std::sin(a) + rel.y() * std::cos(a);
  EXPECT_LT(std::fabs(lateral), 0.1);
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

class GoalieGuardTest : public ::testing::Test {
 protected:
  rcss::ServerParams sp;
  rcss::PlayerType type = rcss::default_player_type(sp);
  GoalieReachTable table{sp, type, 1.1};
};

TEST_F(GoalieGuardTest, ReachTableStepsForwardFasterThanBackAndSideways) {
  EXPECT_EQ(table.cycles(Vec2(0.0, 0.0)), 0.0);
  EXPECT_EQ(table.cycles(Vec2(1.0, 0.0)), 0.0);  // within reach where he stands
  // 1.9 m to go forward: 0.6, 1.44, 2.38 m after 1, 2, 3 dashes, so part way through the third.
  EXPECT_GT(table.cycles(Vec2(3.0, 0.0)), 2.0);
  EXPECT_LE(table.cycles(Vec2(3.0, 0.0)), 3.0);
  EXPECT_NEAR(table.cycles(Vec2(3.0, 0.0)), 2.0 + (1.9 - 1.44) / (2.38 - 1.44), 0.1);
  // Behind his body line he catches only within 0.3 m of it (half the catch area's width less
  // the margin: the catch direction is within +-90 degrees of his body), in front within 1.1 m.
  EXPECT_GT(table.cycles(Vec2(-1.0, 0.0)), 0.0);
  EXPECT_EQ(table.cycles(Vec2(-0.2, 1.0)), 0.0);
  EXPECT_GT(table.cycles(Vec2(-0.5, 1.0)), 0.0);
  // Backward at back_dash_rate 0.7: 0.42, 1.01, 1.67, 2.35, 3.0 m; to within 0.3 m of a point
  // 3 m behind him, part way through the fifth.
  EXPECT_GT(table.cycles(Vec2(-3.0, 0.0)), 4.0);
  EXPECT_LE(table.cycles(Vec2(-3.0, 0.0)), 5.0);
  // Sideways (side_dash_rate 0.4) is slower still, whichever dash direction is best.
  EXPECT_GT(table.cycles(Vec2(0.0, 3.0)), 4.0);
  EXPECT_EQ(table.cycles(Vec2(0.0, 3.0)), table.cycles(Vec2(0.0, -3.0)));
  EXPECT_EQ(table.cycles(Vec2(30.0, 0.0)), GoalieReachTable::kUnreachable);
  EXPECT_EQ(GoalieReachTable().cycles(Vec2(1.0, 0.0)), GoalieReachTable::kUnreachable);
}

TEST_F(GoalieGuardTest, MinimaxSpotLiesTowardsHisBackForACentralBall) {
  const Vec2 ball(-38.0, 0.0);
  const GuardSpot left = minimax_guard(ball, 90.0, table);   // facing +y
  const GuardSpot right = minimax_guard(ball, -90.0, table);
  EXPECT_EQ(left.body, 90.0);
  EXPECT_LT(left.pos.y(), 0.0);  // he backs slower than he steps forward
  EXPECT_NEAR(right.pos.y(), -left.pos.y(), 1e-9);
  EXPECT_NEAR(right.pos.x(), left.pos.x(), 1e-9);
  EXPECT_NEAR(right.margin, left.margin, 1e-9);
  EXPECT_GE(left.pos.x(), -52.0);
  EXPECT_LE(left.pos.x(), -47.0);
}

TEST_F(GoalieGuardTest, MinimaxSpotForAWideBallFavoursTheNearPostAndFacesTheFarOne) {
  const Vec2 wide(-46.5, -11.4);
  const GuardSpot to_far = minimax_guard(wide, 90.0, table);    // facing the far post (+y)
  const GuardSpot to_near = minimax_guard(wide, -90.0, table);
  EXPECT_LT(to_far.pos.y(), goalie_guard_point(wide).y());  // nearer the near post than the bisector
  EXPECT_LT(to_near.pos.y(), goalie_guard_point(wide).y());
  // The search's spot beats the bisector rule's against the worst aim, by a good part of a cycle.
  const ShotAims aims(wide);
  for (const GuardSpot& g : {to_far, to_near}) {
    EXPECT_NEAR(aims.margins(g.pos, g.body, table).worst, g.margin, 1e-9);
    EXPECT_GT(g.margin, aims.margins(goalie_guard_point(wide), g.body, table).worst + 0.3);
  }
}

TEST_F(GoalieGuardTest, FromAWideAngleNearTheByLineHeStandsAcrossThePullBack) {
  // 60 degrees or more off the goal's axis within 20 m: the band is 2-2.7 m in front of the
  // line, across the goal area, and the spot keeps to it on the ball's side; in front of goal,
  // or wide but far, the usual band.
  const Vec2 wide(-45.0, -15.0);  // 63 degrees off the axis, 16.8 m
  ASSERT_GE(guard_band(wide).min_x, -50.5 - 1e-9);
  ASSERT_LE(guard_band(wide).max_x, -49.8 + 1e-9);
  const GuardSpot spot = minimax_guard(wide, 90.0, table, guard_band(wide));
  EXPECT_GE(spot.pos.x(), -50.5 - 1e-9);
  EXPECT_LE(spot.pos.x(), -49.8 + 1e-9);
  EXPECT_LT(spot.pos.y(), 0.0);  // the near post's side
  // Nearer the byline too (the band ends 1.5 m goal-side of the ball).
  const Vec2 byline(-48.5, -14.0);
  const GuardSpot near_line = minimax_guard(byline, 90.0, table, guard_band(byline));
  EXPECT_GE(near_line.pos.x(), -50.5 - 1e-9);
  EXPECT_LE(near_line.pos.x(), -50.0 + 1e-9);
  EXPECT_EQ(guard_band(Vec2(-40.0, 0.0)).max_x, MinimaxGuardOptions{}.max_x);
  EXPECT_EQ(guard_band(Vec2(-43.0, -12.0)).max_x, MinimaxGuardOptions{}.max_x);  // 52 degrees
  EXPECT_EQ(guard_band(Vec2(-40.0, -28.0)).max_x, MinimaxGuardOptions{}.max_x);  // 30.6 m off
}

TEST_F(GoalieGuardTest, ShotAimsMarginsCountTheCyclesToEachAimsPath) {
  // A ball 10.5 m out in front of the goal and a goalie on the goal line: the aims at the posts
  // pass 6.7 m from him sideways, too far; standing in the middle of the line he has no chance
  // at the corners but some at the centre.
  const ShotAims aims(Vec2(-42.0, 0.0));
  const auto centre = aims.margins(Vec2(-52.0, 0.0), 90.0, table);
  EXPECT_LT(centre.worst, -1.0);
  EXPECT_GT(centre.mean, centre.worst);
  // Off to one side he is worse off at the far corner.
  EXPECT_LT(aims.margins(Vec2(-52.0, 3.0), 90.0, table).worst, centre.worst);
  // give_up_below stops early with a worst below it.
  EXPECT_LT(aims.margins(Vec2(-52.0, 3.0), 90.0, table, 5.0).worst, 5.0);
}

}  // namespace
}  // namespace parallax::tactics
