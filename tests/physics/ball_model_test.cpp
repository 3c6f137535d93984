// Ball, kick, tackle, catch and collision functions.
#include <gtest/gtest.h>

#include "physics/ball_model.h"
#include "physics/collision.h"

namespace parallax::physics {
namespace {

const ServerParams sp{};
const PlayerType t0 = rcss::default_player_type(sp);

TEST(BallModel, FreeBallDecaysAndClosedFormMatchesSteps) {
  BallState b{Vec2(0, 0), Vec2(2.0, 0)};
  BallState s = b;
  for (int n = 1; n <= 20; ++n) {
    s = step_ball(sp, s);
    EXPECT_NEAR((ball_pos_after(sp, b, n) - s.pos).norm(), 0.0, 1e-9);
  }
  EXPECT_NEAR(s.vel.x(), 2.0 * std::pow(0.94, 20), 1e-12);
  const int n = ball_cycles_to_travel(sp, 2.0, 10.0);
  EXPECT_LT(ball_pos_after(sp, b, n - 1).x(), 10.0);
  EXPECT_GE(ball_pos_after(sp, b, n).x(), 10.0);
  EXPECT_EQ(ball_cycles_to_travel(sp, 1.0, 40.0), -1);
}

TEST(BallModel, KickRatePenalties) {
  PlayerState p;
  // Touching the body straight ahead: no penalty.
  const Vec2 front(t0.player_size + sp.ball_size, 0);
  EXPECT_NEAR(kick_rate(sp, t0, p, front), 0.027, 1e-12);
  // Straight behind at the edge of the kickable area: both penalties, 50% left.
  const Vec2 back(-t0.kickable_area(sp), 0);
  EXPECT_NEAR(kick_rate(sp, t0, p, back), 0.027 * 0.5, 1e-12);
  EXPECT_EQ(kick_rate(sp, t0, p, Vec2(1.2, 0)), 0.0);
  const Vec2 a = kick_accel(sp, t0, p, {front, Vec2::Zero()}, 100, 90);
  EXPECT_NEAR(a.y(), 2.7, 1e-12);
  EXPECT_NEAR(kick_max_rand(sp, t0, p, {front, Vec2::Zero()}, 100), 0.1, 1e-12);
}

TEST(BallModel, AccelAndSpeedCaps) {
  const Vec2 v = ball_velocity_before_noise(sp, Vec2(2.5, 0), Vec2(3.0, 0));
  EXPECT_NEAR(v.x(), 3.0, 1e-12);
  const Vec2 w = ball_velocity_before_noise(sp, Vec2(0, 0), Vec2(0, 2.9));
  EXPECT_NEAR(w.y(), 2.7, 1e-12);
}

TEST(BallModel, TackleGeometry) {
  PlayerState p;
  EXPECT_DOUBLE_EQ(tackle_fail_probability(sp, p, Vec2(-0.5, 0)), 1.0);  // behind
  EXPECT_NEAR(tackle_fail_probability(sp, p, Vec2(1.0, 0)), std::pow(0.5, 6), 1e-12);
  EXPECT_DOUBLE_EQ(tackle_fail_probability(sp, p, Vec2(2.1, 0)), 1.0);
  const Vec2 a = tackle_accel(sp, p, {Vec2(1, 0), Vec2::Zero()}, 0);
  EXPECT_NEAR(a.x(), 2.7, 1e-12);
}

TEST(BallModel, CatchArea) {
  PlayerState g;
  PlayerType t = t0;
  EXPECT_DOUBLE_EQ(catch_probability(sp, t, g, Vec2(1.0, 0.2), 0), 1.0);
  EXPECT_DOUBLE_EQ(catch_probability(sp, t, g, Vec2(1.0, 0.6), 0), 0.0);
  EXPECT_DOUBLE_EQ(catch_probability(sp, t, g, Vec2(0.0, 1.0), 90), 1.0);
  t.catchable_area_l_stretch = 1.25;  // L from 0.9 to 1.5
  EXPECT_NEAR(catch_probability(sp, t, g, Vec2(1.2, 0), 0), 0.5, 1e-12);
}

TEST(Collision, OverlapsArePushedApartAndDamped) {
  std::vector<Body> bodies = {{Vec2(0, 0), Vec2(1, 0), 0.3, false, false},
                              {Vec2(0.4, 0), Vec2(-1, 0), 0.3, false, false},
                              {Vec2(10, 0), Vec2(1, 0), 0.085, true, false}};
  EXPECT_TRUE(resolve_collisions(bodies, true));
  EXPECT_GE((bodies[0].pos - bodies[1].pos).norm(), 0.6);
  EXPECT_NEAR(bodies[0].pos.x() + bodies[1].pos.x(), 0.4, 1e-6);
  EXPECT_NEAR(bodies[0].vel.x(), -0.1, 1e-12);
  EXPECT_FALSE(bodies[2].collided);
  // Outside play_on the ball stays and only the player moves.
  std::vector<Body> b2 = {{Vec2(0, 0), Vec2::Zero(), 0.085, true, false},
                          {Vec2(0.2, 0), Vec2::Zero(), 0.3, false, false}};
  resolve_collisions(b2, false);
  EXPECT_EQ(b2[0].pos, Vec2(0, 0));
  EXPECT_NEAR(b2[1].pos.x(), 0.385, 1e-6);
}

}  // namespace
}  // namespace parallax::physics
