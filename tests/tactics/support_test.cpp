// Support positions while a teammate has the ball: ahead of the formation spot, onside, off a
// pass lane an opponent blocks, away from a teammate, and last cycle's spot kept.
#include "tactics/support.h"
#include "tactics/team_decision.h"

#include <gtest/gtest.h>

namespace parallax::tactics {
namespace {

SupportScene scene(const Vec2& ball, std::vector<Vec2> opponents = {}) {
  SupportScene s;
  s.ball = ball;
  s.opponents = std::move(opponents);
  return s;
}

TEST(Support, ForwardsStandAheadOfTheirFormationSpotAndOnside) {
  const Vec2 spot(10.0, -15.0), ball(-5.0, -5.0);
  const Vec2 p = support_position(spot, Role::kForward, 30.0, scene(ball));
  EXPECT_GE(p.x(), spot.x() + support_push(Role::kForward) - 0.1);
  EXPECT_LE(p.x(), 29.0 + 1e-9);
  // With the offside line at 12 he stays a metre behind it.
  const Vec2 q = support_position(spot, Role::kForward, 12.0, scene(ball));
  EXPECT_LE(q.x(), 11.0 + 1e-9);
  EXPECT_GT(support_push(Role::kForward), support_push(Role::kDefender));
}

TEST(Support, MovesOffALaneAnOpponentBlocks) {
  // The pushed spot (20, 0) is straight ahead of the ball at (0, 0); an opponent stands on that
  // lane at (10, 0): the chosen spot has a lane he no longer blocks, and is better scored.
  const Vec2 spot(10.0, 0.0), ball(0.0, 0.0), opp(10.0, 0.0);
  const Vec2 pushed(20.0, 0.0);
  const Vec2 p = support_position(spot, Role::kForward, 40.0, scene(ball, {opp}));
  const Vec2 lane = p - ball;
  const double along = (opp - ball).dot(lane) / lane.squaredNorm();
  const double off = ((opp - ball) - along * lane).norm();
  EXPECT_GT(off, 2.0);
  EXPECT_GT(support_score(p, pushed, scene(ball, {opp})), support_score(pushed, pushed, scene(ball, {opp})));
  EXPECT_LT(geom::dist(p, pushed), 6.5);
}

TEST(Support, KeepsRoomFromAMarker) {
  // A marker stands on the pushed spot (7, 10): the player moves at least 2 m away from him.
  const Vec2 spot(0.0, 10.0), ball(-10.0, 0.0), marker(7.0, 10.0);
  const Vec2 p = support_position(spot, Role::kMidfielder, 40.0, scene(ball, {marker}));
  EXPECT_GT(geom::dist(p, marker), 2.0);
}

TEST(Support, KeepsRoomFromATeammate) {
  // A teammate stands on the pushed spot (7, 10): the player spreads out at least 2.5 m from him,
  // and without him stays on the spot.
  const Vec2 spot(0.0, 10.0), ball(-10.0, 0.0), mate(7.0, 10.0);
  SupportScene crowded = scene(ball);
  crowded.teammates = {mate};
  EXPECT_GT(geom::dist(support_position(spot, Role::kMidfielder, 40.0, crowded), mate), 2.5);
  EXPECT_LT(geom::dist(support_position(spot, Role::kMidfielder, 40.0, scene(ball)), mate), 1e-9);
}

TEST(Support, LastCyclesSpotIsKeptUnlessAnotherIsClearlyBetter) {
  // Nobody about: the pushed spot (20, 0) is best, but last cycle's spot 3 m from it scores
  // within the keep bonus and is kept; one 6 m back is not.
  const Vec2 spot(10.0, 0.0), ball(0.0, 0.0), pushed(20.0, 0.0);
  const Vec2 near(20.0, 3.0), far(14.0, 0.0);
  const SupportScene open = scene(ball);
  ASSERT_GT(support_score(pushed, pushed, open), support_score(near, pushed, open));
  EXPECT_LT(geom::dist(support_position(spot, Role::kForward, 40.0, open, near), near), 1e-9);
  EXPECT_LT(geom::dist(support_position(spot, Role::kForward, 40.0, open, far), pushed), 1e-9);
  // Kept only onside: with the line at 18 the kept spot is pulled back behind it.
  EXPECT_LE(support_position(spot, Role::kForward, 18.0, open, near).x(), 17.0 + 1e-9);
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
