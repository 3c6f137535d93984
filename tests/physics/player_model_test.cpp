// The player step functions against numbers the server documents or that were seen live.
#include <gtest/gtest.h>

#include <random>

#include "physics/player_model.h"

namespace parallax::physics {
namespace {

const ServerParams sp{};
const PlayerType t0 = rcss::default_player_type(sp);

TEST(PlayerModel, DashDirectionRates) {
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, 0), 1.0);
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, 90), 0.4);
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, -90), 0.4);
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, 180), 0.7);
  EXPECT_NEAR(dash_dir_rate(sp, 45), 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(clamp_dash_dir(sp, 33.6), 34.0);
  EXPECT_DOUBLE_EQ(clamp_dash_power(sp, -50), 0.0);
}

TEST(PlayerModel, FullDashFromRestAndStaminaAsSeenLive) {
  PlayerState s;
  const PlayerState n = step_player(sp, t0, s, {BodyAction::kDash, 100, 0, 0, {}});
  EXPECT_NEAR(n.pos.x(), 0.6, 1e-12);  // 100 * 0.006
  EXPECT_NEAR(n.vel.x(), 0.24, 1e-12);
  EXPECT_DOUBLE_EQ(n.stamina, 7945.0);  // 8000 - 100 + 45
  EXPECT_DOUBLE_EQ(n.capacity, 130600.0 - 45.0);
}

TEST(PlayerModel, TerminalSpeedOfTypeZeroIsOne) {
  PlayerState s;
  for (int i = 0; i < 60; ++i) s = step_player(sp, t0, s, {BodyAction::kDash, 100, 0, 0, {}});
  EXPECT_NEAR(s.vel.x() / t0.player_decay, 1.0, 1e-6);  // speed before decay
}

TEST(PlayerModel, SideDashMovesSideways) {
  PlayerState s;
  s.body = 90;
  const Vec2 a = dash_accel(sp, t0, s, 100, -90);
  EXPECT_NEAR(a.x(), 0.24, 1e-12);  // body 90 - 90 = +x, 40%
  EXPECT_NEAR(a.y(), 0.0, 1e-12);
}

TEST(PlayerModel, LowStaminaLimitsThePowerToExtraStamina) {
  PlayerState s;
  s.stamina = 0;
  const DashEffect e = dash_effect(sp, t0, s, 100, 0);
  EXPECT_DOUBLE_EQ(e.consumed, t0.extra_stamina);
  EXPECT_NEAR(e.accel.x(), 50 * 0.006, 1e-12);
}

TEST(PlayerModel, TurnInertia) {
  EXPECT_NEAR(max_turn_angle(sp, t0, Vec2(1.0, 0)), 30.0, 1e-12);
  EXPECT_NEAR(turn_angle(sp, t0, Vec2::Zero(), 400), 180.0, 1e-12);
  EXPECT_NEAR(turn_moment_for(t0, Vec2(0.2, 0), 45), 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(neck_after(sp, 80, 30), 90.0);
  EXPECT_DOUBLE_EQ(neck_after(sp, -10, -300), -90.0);
}

TEST(PlayerModel, EffortAndRecoveryDropBelowThresholds) {
  PlayerState s;
  s.stamina = 2000;
  update_stamina(sp, t0, s);
  EXPECT_DOUBLE_EQ(s.recovery, 1.0 - 0.002);
  EXPECT_DOUBLE_EQ(s.effort, 1.0 - 0.005);
  EXPECT_NEAR(s.stamina, 2000 + 0.998 * 45, 1e-9);
}

TEST(PlayerModel, SpeedCapApplies) {
  PlayerType fast = t0;
  fast.player_speed_max = 0.5;
  const Vec2 v = velocity_before_noise(sp, fast, Vec2(0.45, 0), Vec2(0.6, 0));
  EXPECT_NEAR(v.norm(), 0.5, 1e-12);
}

}  // namespace
}  // namespace parallax::physics

namespace parallax::physics {
namespace {

// The planners' shortcut gives exactly the acceleration of the full two-leg model.
TEST(PlayerModel, DashAccelShortcutEqualsTheTwoLegModel) {
  const rcss::ServerParams sp;
  rcss::PlayerType type = rcss::default_player_type(sp);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    PlayerState s;
    s.body = -180.0 + 360.0 * u(rng);
    s.effort = 0.6 + 0.4 * u(rng);
    s.stamina = i % 5 == 0 ? 30.0 * u(rng) : 8000.0 * u(rng);
    s.vel = Vec2(u(rng) - 0.5, u(rng) - 0.5);
    type.dash_power_rate = 0.005 + 0.001 * u(rng);
    const double power = -120.0 + 240.0 * u(rng), dir = -200.0 + 400.0 * u(rng);
    const Vec2 a = dash_accel(sp, type, s, power, dir), b = dash_effect(sp, type, s, power, dir).accel;
    ASSERT_EQ(a.x(), b.x()) << power << " " << dir;
    ASSERT_EQ(a.y(), b.y()) << power << " " << dir;
    // With the dash's unit vector at hand (the reach planner's inner loop).
    const Vec2 c = dash_accel(sp, type, s, power, dir, geom::polar(1.0, s.body + clamp_dash_dir(sp, dir)));
    ASSERT_EQ(c.x(), b.x()) << power << " " << dir;
    ASSERT_EQ(c.y(), b.y()) << power << " " << dir;
    // A simulated step takes the shortcut too: the same state as the two-leg model's.
    PlayerState want = s;
    const DashEffect e = dash_effect(sp, type, s, power, dir);
    want.stamina = std::max(0.0, want.stamina - e.consumed);
    move_player(sp, type, want, e.accel);
    update_stamina(sp, type, want);
    PlayerCommand cmd;
    cmd.action = BodyAction::kDash;
    cmd.power = power;
    cmd.dir = dir;
    const PlayerState got = step_player(sp, type, s, cmd);
    ASSERT_EQ(got.pos.x(), want.pos.x());
    ASSERT_EQ(got.pos.y(), want.pos.y());
    ASSERT_EQ(got.vel.x(), want.vel.x());
    ASSERT_EQ(got.stamina, want.stamina) << power;
    ASSERT_EQ(got.effort, want.effort);
  }
}

}  // namespace
}  // namespace parallax::physics
