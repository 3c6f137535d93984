// Where the referee puts the ball at each restart (rcssserver referee.cpp), in our frame, and the
// world model following it: a ball last seen in our net is on the centre spot at the kick-off.
#include "world/referee_ball.h"

#include <gtest/gtest.h>

#include "support/server_messages.h"
#include "world/world_model.h"

namespace parallax::world {
namespace {

using rcss::PlayMode;
using rcss::PlayModeKind;
using rcss::Side;

PlacementInput input(PlayModeKind k, Side named, Side ours, geom::Vec2 est) {
  PlacementInput in;
  in.mode = PlayMode{k, named};
  in.our_side = ours;
  in.estimate = est;
  return in;
}

TEST(RefereeBall, KickOffIsOnTheCentreSpot) {
  const auto p = referee_ball_placement(input(PlayModeKind::kKickOff, Side::kRight, Side::kLeft, {-55.2, 4.1}));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->pos.norm(), 0.0, 1e-9);
}

TEST(RefereeBall, KickInOnTheTouchLineAtTheCrossing) {
  const auto p = referee_ball_placement(input(PlayModeKind::kKickIn, Side::kLeft, Side::kLeft, {20.3, -35.1}));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->pos.x(), 20.3, 1e-9);
  EXPECT_NEAR(p->pos.y(), -34.0, 1e-9);
  const auto q = referee_ball_placement(input(PlayModeKind::kKickIn, Side::kRight, Side::kLeft, {60.0, 33.0}));
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->pos.x(), 52.5, 1e-9);  // clamped to the pitch
  EXPECT_NEAR(q->pos.y(), 34.0, 1e-9);
}

TEST(RefereeBall, CornerAndGoalKickByWhoseRestartItIs) {
  // Our corner is at their goal line (+x in our frame), theirs at ours, whichever side we play.
  for (Side ours : {Side::kLeft, Side::kRight}) {
    const Side theirs = rcss::opposite(ours);
    auto c = referee_ball_placement(input(PlayModeKind::kCornerKick, ours, ours, {53, 5}));
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->pos.x(), 51.5, 1e-9);
    EXPECT_NEAR(c->pos.y(), 33.0, 1e-9);
    c = referee_ball_placement(input(PlayModeKind::kCornerKick, theirs, ours, {-53, -5}));
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->pos.x(), -51.5, 1e-9);
    EXPECT_NEAR(c->pos.y(), -33.0, 1e-9);
    auto g = referee_ball_placement(input(PlayModeKind::kGoalKick, ours, ours, {-54, 12}));
    ASSERT_TRUE(g);
    EXPECT_NEAR(g->pos.x(), -47.0, 1e-9);
    EXPECT_NEAR(g->pos.y(), 9.16, 1e-9);
    g = referee_ball_placement(input(PlayModeKind::kGoalKick, theirs, ours, {54, -2}));
    ASSERT_TRUE(g);
    EXPECT_NEAR(g->pos.x(), 47.0, 1e-9);
    EXPECT_NEAR(g->pos.y(), -9.16, 1e-9);
  }
}

TEST(RefereeBall, CaughtBallIsInFrontOfTheGoalie) {
  auto in = input(PlayModeKind::kFreeKick, Side::kLeft, Side::kLeft, {-30, 0});
  EXPECT_FALSE(referee_ball_placement(in));  // a foul's free kick: where the ball was
  in.catcher_pos = geom::Vec2(-48, 2);
  in.catcher_body = 90;
  const auto p = referee_ball_placement(in);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->pos.x(), -48.0, 1e-9);
  EXPECT_NEAR(p->pos.y(), 2.385, 1e-9);
  EXPECT_FALSE(referee_ball_placement(input(PlayModeKind::kPlayOn, Side::kLeft, Side::kLeft, {1, 1})));
}

TEST(RefereeBall, WorldModelMovesAGhostToTheKickOff) {
  // The ball seen in our net; after the goal the kick-off puts it on the centre spot, for both
  // estimators, long before anyone sees it there.
  using test::parse;
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm("Parallax", WorldModelConfig{e});
    wm.on_message(parse("(init l 1 play_on)"));
    for (int t = 1; t <= 3; ++t) {
      wm.on_message(parse(test::sb(t)));
      wm.on_message(parse(test::make_see(t, {-45, 0}, 0.0, {-40, 1})));
      wm.on_commands_sent({});
    }
    ASSERT_LT(geom::dist(wm.ball().pos, geom::Vec2(-40, 1)), 1.0);
    wm.on_message(parse("(hear 4 referee goal_r_1)"));
    EXPECT_GT(geom::dist(wm.ball().pos, geom::Vec2(0, 0)), 30.0);
    wm.on_message(parse("(hear 4 referee kick_off_l)"));
    EXPECT_LT(wm.ball().pos.norm(), 0.2) << static_cast<int>(e);
    EXPECT_LT(wm.ball().vel.norm(), 0.05);
    wm.on_message(parse(test::sb(5)));
    EXPECT_LT(wm.ball().pos.norm(), 0.2);
    // Their corner kick on our left: at (-51.5, -33) in our frame.
    wm.on_message(parse("(hear 6 referee corner_kick_r)"));
    EXPECT_LT(geom::dist(wm.ball().pos, geom::Vec2(-51.5, 33.0 * (wm.ball().pos.y() > 0 ? 1 : -1))), 0.2);
  }
}

TEST(RefereeBall, AfterTheirGoalieCatchesTheBallIsWithHim) {
  using test::parse;
  WorldModel wm("Parallax");
  wm.on_message(parse("(init l 9 play_on)"));
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(test::sb(t)));
    std::string see = test::make_see(t, {30, 0}, 0.0, {40, 2});
    see.insert(see.size() - 1, " ((p \"HELIOS\" 1 goalie) 20.1 0 0 0 0 0)");
    wm.on_message(parse(see));
    wm.on_commands_sent({});
  }
  ASSERT_FALSE(wm.opponents().empty());
  const geom::Vec2 goalie = wm.opponents().front().pos;
  ASSERT_GT(goalie.x(), 45.0);
  wm.on_message(parse("(hear 4 referee goalie_catch_ball_r)"));
  wm.on_message(parse("(hear 4 referee free_kick_r)"));
  EXPECT_LT(geom::dist(wm.ball().pos, goalie), 0.6);
}

}  // namespace
}  // namespace parallax::world
