// Kick skills driven through the model's step loop: every multi-kick reaches its target
// velocity, the ball stays kickable (and off the body) between kicks.
#include <gtest/gtest.h>

#include <random>

#include "physics/ball_model.h"
#include "skills/kick.h"
#include "rcss/sexp.h"
#include "skills/sim.h"

namespace parallax::skills {
namespace {

using test::Sim;

struct KickRun {
  int kicks = 0;
  Vec2 final_vel = Vec2::Zero();  // right after the last kick, before decay
  bool left_area = false;
};

// Kicks with kick_to_velocity (re-planned every cycle) as many times as the first plan said.
KickRun run_kicks(Sim& sim, const Vec2& target, int planned) {
  KickRun r;
  for (int k = 0; k < planned; ++k) {
    const auto c = kick_to_velocity(sim.ctx(), target);
    if (!c) break;
    sim.step(c);
    ++r.kicks;
    r.final_vel = sim.ball.vel / sim.sp.ball_decay;
    const double d = (sim.ball.pos - sim.self.pos).norm();
    if (k + 1 < planned &&
        (d > sim.type.kickable_area(sim.sp) || d < sim.type.player_size + sim.sp.ball_size))
      r.left_area = true;
  }
  return r;
}

TEST(KickToVelocity, EveryPlanReachesItsTargetInTheModel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int multi = 0, ok = 0;
  for (int i = 0; i < 150; ++i) {
    Sim sim;
    sim.self.body = 180 * u(rng);
    sim.self.vel = Vec2(0.1 * u(rng), 0.1 * u(rng));
    sim.ball.pos = sim.self.pos + geom::polar(0.45 + 0.5 * (u(rng) + 1.0) / 2.0, 180 * u(rng));
    sim.ball.vel = Vec2(0.3 * u(rng), 0.3 * u(rng));
    const Vec2 target = geom::polar(1.0 + 1.7 * (u(rng) + 1.0) / 2.0, 180 * u(rng));
    const KickPlan plan = plan_kick(sim.ctx(), target);
    if (!plan.ok) continue;
    ++ok;
    multi += plan.kicks.size() > 1;
    const KickRun run = run_kicks(sim, target, static_cast<int>(plan.kicks.size()));
    EXPECT_EQ(run.kicks, static_cast<int>(plan.kicks.size())) << "case " << i;
    EXPECT_LE((run.final_vel - target).norm(), KickOptions{}.tolerance + 1e-3) << "case " << i;
    EXPECT_FALSE(run.left_area) << "case " << i;
  }
  EXPECT_GT(ok, 120);    // most targets up to 2.7 m/cycle are reachable in three kicks
  EXPECT_GT(multi, 40);  // and many of them need more than one
}

TEST(KickToVelocity, FewestKicksAndAvoidsOpponents) {
  Sim sim;
  sim.ball.pos = Vec2(0.5, 0);
  // A soft pass ahead: one kick.
  EXPECT_EQ(plan_kick(sim.ctx(), Vec2(1.5, 0)).kicks.size(), 1u);
  // Full speed forwards from a ball behind us: needs more than one kick.
  sim.ball.pos = Vec2(-0.8, 0);
  const KickPlan back = plan_kick(sim.ctx(), Vec2(2.6, 0));
  EXPECT_TRUE(back.ok);
  EXPECT_GT(back.kicks.size(), 1u);
  // An opponent next to us: no intermediate ball position within his reach.
  sim.opponents.push_back({Vec2(0, 1.5), 1.085});
  const KickPlan safe = plan_kick(sim.ctx(), Vec2(2.6, 0));
  EXPECT_TRUE(safe.ok);
  for (std::size_t k = 0; k + 1 < safe.kicks.size(); ++k)
    EXPECT_GT((safe.kicks[k].ball_pos_after - Vec2(0, 1.5)).norm(), 1.085 + 1.0);
}

TEST(StopBall, KillsASlowBall) {
  Sim sim;
  sim.ball.pos = Vec2(0.6, 0.1);
  sim.ball.vel = Vec2(-0.4, 0.3);
  sim.step(stop_ball(sim.ctx()));
  EXPECT_LT(sim.ball.vel.norm(), 1e-3);
}

TEST(FastestKick, BeatsTheSingleKickAndKeepsTheDirection) {
  Sim sim;
  sim.ball.pos = Vec2(-0.6, 0.3);  // behind: a single kick is weak here
  const double dir = 30.0;
  KickOptions one;
  one.max_kicks = 1;
  const KickPlan single = fastest_kick(sim.ctx(), dir, one);
  const KickPlan best = fastest_kick(sim.ctx(), dir);
  EXPECT_GT(best.achieved.norm(), single.achieved.norm() + 0.3);
  EXPECT_GT(best.achieved.norm(), 2.5);
  EXPECT_NEAR(geom::angle_diff_deg(geom::dir_deg(best.achieved), dir), 0.0, 2.0);
}

TEST(HoldBall, KeepsTheBallKickableAndAwayFromTheOpponent) {
  Sim sim;
  sim.ball.pos = Vec2(0.6, 0);
  const Vec2 opp(1.8, 0);
  sim.opponents.push_back({opp, 1.085});
  for (int i = 0; i < 5; ++i) {
    const auto c = hold_ball(sim.ctx());
    ASSERT_TRUE(c);
    sim.step(c);
    const double d = (sim.ball.pos - sim.self.pos).norm();
    EXPECT_LE(d, sim.type.kickable_area(sim.sp)) << "cycle " << i;
    EXPECT_GT((sim.ball.pos - opp).norm(), 1.085 + 0.5) << "cycle " << i;
  }
  EXPECT_LT(sim.ball.pos.x(), sim.self.pos.x());  // on the side away from him
}

TEST(HoldBall, LeavesRoomForTheKickNoiseOfAMovingBall) {
  // A noisy kicker (kick_rand 0.2, the hetero types' largest) stops a ball rolling past at 1 m a
  // cycle, an opponent 4 m off: the held ball's noise-free spot plus the kick's noise disc stays
  // inside the kickable area (the outer ring, chosen for the room from the opponent, would not).
  Sim sim;
  sim.type.kick_rand = 0.2;
  sim.ball.pos = Vec2(0.5, -0.3);
  sim.ball.vel = Vec2(0.0, 1.0);
  sim.opponents.push_back({Vec2(4.0, 0.0), 1.085});
  const auto c = hold_ball(sim.ctx());
  ASSERT_TRUE(c);
  const auto e = rcss::read_sexp(c->text);
  ASSERT_TRUE(e.value);
  const double power = *e.value->items[1].number(), dir = *e.value->items[2].number();
  const Vec2 accel = physics::kick_accel(sim.sp, sim.type, sim.self, sim.ball, power, dir);
  const double noise = physics::kick_max_rand(sim.sp, sim.type, sim.self, sim.ball, power);
  const Vec2 next_ball = sim.ball.pos + sim.ball.vel + accel;
  const Vec2 next_self = sim.self.pos + sim.self.vel;
  EXPECT_LE((next_ball - next_self).norm() + noise, sim.type.kickable_area(sim.sp));
  EXPECT_GT((next_ball - next_self).norm(), sim.type.player_size + sim.sp.ball_size);
}

}  // namespace
}  // namespace parallax::skills
