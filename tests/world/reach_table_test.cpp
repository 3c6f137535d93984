// Reach tables against step-by-step simulated dashes.
#include "world/reach_table.h"

#include <gtest/gtest.h>

namespace parallax::world {
namespace {

struct Sim {
  geom::Vec2 pos{0, 0}, vel{0, 0};
  // One server step for a dash of power 100 towards body + rel (no noise).
  void dash(const rcss::ServerParams& sp, const rcss::PlayerType& t, double body, double rel) {
    const double a = t.effort_max * 100 * t.dash_power_rate * dash_dir_rate(sp, rel);
    vel += geom::polar(a, body + rel);
    if (vel.norm() > t.player_speed_max) vel *= t.player_speed_max / vel.norm();
    pos += vel;
    vel *= t.player_decay;
  }
};

TEST(ReachTable, FromRestMatchesSimulationAndNotes) {
  rcss::ServerParams sp;
  const rcss::PlayerType t = rcss::default_player_type(sp);
  const ReachTable r(sp, t, 10);
  Sim s;
  for (int k = 1; k <= 10; ++k) {
    s.dash(sp, t, 0, 0);
    EXPECT_NEAR(r.from_rest(k), s.pos.x(), 1e-12) << k;
  }
  // denoising-notes.md: 0.60, 1.44, 2.38, 3.35, 4.34 m in 1..5 cycles.
  EXPECT_NEAR(r.from_rest(1), 0.60, 0.005);
  EXPECT_NEAR(r.from_rest(2), 1.44, 0.005);
  EXPECT_NEAR(r.from_rest(5), 4.34, 0.01);
}

TEST(ReachTable, KnownBodyExtraMatchesSimulationBelowTheCap) {
  rcss::ServerParams sp;
  rcss::PlayerType t = rcss::default_player_type(sp);
  t.player_speed_max = 100;  // no cap: the linear part is exact
  const ReachTable r(sp, t, 8);
  for (double rel : {0.0, 45.0, 90.0, 135.0, 180.0, -60.0}) {
    Sim moving, drifting;
    moving.vel = drifting.vel = geom::Vec2(0.3, -0.1);
    for (int k = 1; k <= 8; ++k) {
      moving.dash(sp, t, 20.0, rel);
      drifting.pos += drifting.vel;
      drifting.vel *= t.player_decay;
      EXPECT_NEAR((moving.pos - drifting.pos).norm(), r.dash_extra(k, rel), 1e-9) << rel << " " << k;
      // The shape (body 20) contains the simulated extra displacement.
      EXPECT_TRUE(r.shape_with_body(k, 20.0).contains(moving.pos - drifting.pos, 1e-9));
      EXPECT_TRUE(r.shape(k).contains(moving.pos - drifting.pos, 1e-9));
    }
  }
}

TEST(ReachTable, ShapesBoundCappedSimulationAndGrowWithK) {
  rcss::ServerParams sp;
  const rcss::PlayerType t = rcss::default_player_type(sp);
  const ReachTable r(sp, t, 10);
  for (int i = 0; i < 16; ++i) {
    Sim s;
    for (int k = 1; k <= 10; ++k) {
      s.dash(sp, t, 22.5 * i, 0);
      EXPECT_TRUE(r.shape(k).contains(s.pos, 1e-9));
      EXPECT_LE(s.pos.norm(), r.unknown(k));
    }
  }
  for (int k = 1; k < 10; ++k) EXPECT_LT(r.shape(k).area(), r.shape(k + 1).area());
  EXPECT_GT(r.noise_extra(3), r.noise_extra(1));
  EXPECT_EQ(r.shape(0).area(), 0.0);
}

}  // namespace
}  // namespace parallax::world
