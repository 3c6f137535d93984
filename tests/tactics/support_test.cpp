// Support positions while a teammate has the ball: ahead of the formation spot, onside, and off
// a pass lane an opponent blocks.
#include "tactics/support.h"
#include "tactics/team_decision.h"

#include <gtest/gtest.h>

namespace parallax::tactics {
namespace {

TEST(Support, ForwardsStandAheadOfTheirFormationSpotAndOnside) {
  const Vec2 spot(10.0, -15.0), ball(-5.0, -5.0);
  const Vec2 p = support_position(spot, Role::kForward, ball, 30.0, {});
  EXPECT_GE(p.x(), spot.x() + support_push(Role::kForward) - 0.1);
  EXPECT_LE(p.x(), 29.0 + 1e-9);
  // With the offside line at 12 he stays a metre behind it.
  const Vec2 q = support_position(spot, Role::kForward, ball, 12.0, {});
  EXPECT_LE(q.x(), 11.0 + 1e-9);
  EXPECT_GT(support_push(Role::kForward), support_push(Role::kDefender));
}

TEST(Support, MovesOffALaneAnOpponentBlocks) {
  // The pushed spot (20, 0) is straight ahead of the ball at (0, 0); an opponent stands on that
  // lane at (10, 0): the chosen spot has a lane he no longer blocks, and is better scored.
  const Vec2 spot(10.0, 0.0), ball(0.0, 0.0), opp(10.0, 0.0);
  const Vec2 pushed(20.0, 0.0);
  const Vec2 p = support_position(spot, Role::kForward, ball, 40.0, {opp});
  const Vec2 lane = p - ball;
  const double along = (opp - ball).dot(lane) / lane.squaredNorm();
  const double off = ((opp - ball) - along * lane).norm();
  EXPECT_GT(off, 2.0);
  EXPECT_GT(support_score(p, pushed, ball, {opp}), support_score(pushed, pushed, ball, {opp}));
  EXPECT_LT(geom::dist(p, pushed), 6.5);
}

TEST(Support, KeepsRoomFromAMarker) {
  // A marker stands on the pushed spot (7, 10): the player moves at least 2 m away from him.
  const Vec2 spot(0.0, 10.0), ball(-10.0, 0.0), marker(7.0, 10.0);
  const Vec2 p = support_position(spot, Role::kMidfielder, ball, 40.0, {marker});
  EXPECT_GT(geom::dist(p, marker), 2.0);
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

TEST(Passer, TheKickerIsTheOneTheBallLeaves) {
  // Ball 1 m from him moving away at 1.3 m/s: he has just kicked it. Moving towards him, too
  // slow, or far from him: not.
  const Vec2 him(0.0, 0.0), ball(1.0, 0.0);
  EXPECT_TRUE(just_kicked_by(him, ball, Vec2(1.3, 0.2)));
  EXPECT_FALSE(just_kicked_by(him, ball, Vec2(-1.3, 0.0)));
  EXPECT_FALSE(just_kicked_by(him, ball, Vec2(0.3, 0.0)));
  EXPECT_FALSE(just_kicked_by(him, Vec2(6.0, 0.0), Vec2(1.3, 0.0)));
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

TEST(OffsideLine, SecondLastOpponentBallOrHalfWayLine) {
  // Their goalie at 50, defenders at 30 and 38: the second-last is at 38.
  EXPECT_DOUBLE_EQ(offside_line(10.0, {30.0, 50.0, 38.0, 5.0}), 38.0);
  // The ball beyond him: the ball.
  EXPECT_DOUBLE_EQ(offside_line(44.0, {30.0, 50.0, 38.0}), 44.0);
  // Everyone in our half: never behind the half-way line.
  EXPECT_DOUBLE_EQ(offside_line(-20.0, {-10.0, -30.0, -5.0}), 0.0);
  // Only one known: the half-way line.
  EXPECT_DOUBLE_EQ(offside_line(-20.0, {50.0}), 0.0);
}

}  // namespace
}  // namespace parallax::tactics
