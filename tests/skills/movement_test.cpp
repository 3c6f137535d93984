// Movement skills driven through the model's own step loop.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "physics/reach.h"
#include "skills/movement.h"
#include "skills/sim.h"

namespace parallax::skills {
namespace {

using test::Sim;

// Runs go_to_point until it says "there"; returns the cycles used (-1 if it never arrives).
int run_go_to(Sim& sim, const Vec2& target, double tol, int limit = 80) {
  for (int n = 0; n <= limit; ++n) {
    const auto c = go_to_point(sim.ctx(), target, tol);
    if (!c) return n;
    sim.step(c);
  }
  return -1;
}

TEST(GoToPoint, ExecutionTakesExactlyThePredictedCycles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Sim sim;
    sim.type.player_decay = 0.4 + 0.1 * u(rng);
    sim.type.inertia_moment = 5.0 + 25.0 * (sim.type.player_decay - 0.4);
    sim.self.pos = Vec2(10 * u(rng), 10 * u(rng));
    sim.self.vel = Vec2(0.3 * u(rng), 0.3 * u(rng));
    sim.self.body = 180 * u(rng);
    const Vec2 target(15 * u(rng), 15 * u(rng));
    const double tol = 0.3 + 0.5 * (u(rng) + 1.0);
    const int predicted = go_to_point_cycles(sim.ctx(), target, tol);
    ASSERT_GE(predicted, 0);
    EXPECT_EQ(run_go_to(sim, target, tol), predicted) << "case " << i;
    EXPECT_LE((sim.self.pos - target).norm(), tol);
  }
}

// Brute force over short command sequences (turns towards the target, dashes in 24 directions at
// full or landing power): no sequence arrives earlier than the planner.
int brute_force_min(const Sim& start, const Vec2& target, double tol, int depth) {
  std::function<bool(const physics::PlayerState&, int)> search = [&](const physics::PlayerState& s,
                                                                     int left) -> bool {
    if ((s.pos - target).norm() <= tol) return true;
    if (left == 0) return false;
    std::vector<physics::PlayerCommand> options;
    physics::PlayerCommand turn;
    turn.action = physics::BodyAction::kTurn;
    turn.moment = physics::turn_moment_for(start.type, s.vel,
                                           geom::angle_diff_deg(geom::dir_deg(target - s.pos - s.vel), s.body));
    options.push_back(turn);
    for (int d = -180; d < 180; d += 15)
      for (double p : {100.0, 50.0}) {
        physics::PlayerCommand dash;
        dash.action = physics::BodyAction::kDash;
        dash.power = p;
        dash.dir = d;
        options.push_back(dash);
      }
    for (const auto& c : options)
      if (search(physics::step_player(start.sp, start.type, s, c), left - 1)) return true;
    return false;
  };
  for (int n = 0; n <= depth; ++n)
    if (search(start.self, n)) return n;
  return depth + 1;
}

TEST(GoToPoint, NoShortSequenceBeatsThePlanner) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    Sim sim;
    sim.self.body = 180 * u(rng);
    sim.self.vel = Vec2(0.2 * u(rng), 0.2 * u(rng));
    const Vec2 target = geom::polar(0.5 + 1.5 * (u(rng) + 1.0), 180 * u(rng));
    const double tol = 0.5;
    const int planned = go_to_point_cycles(sim.ctx(), target, tol);
    if (planned > 3) continue;  // the brute force is exponential; short moves only
    ++checked;
    EXPECT_LE(planned, brute_force_min(sim, target, tol, planned)) << "case " << i;
  }
  EXPECT_GT(checked, 10);
}

TEST(GoToPoint, SideStepUsesOmniDashInsteadOfTurning) {
  Sim sim;
  sim.self.body = 0;
  const Vec2 target(0, 0.5);  // straight to the right, close
  const auto c = go_to_point(sim.ctx(), target, 0.3);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, rcss::CommandKind::kDash);
  EXPECT_EQ(go_to_point_cycles(sim.ctx(), target, 0.3), 1);  // a turn first would need 2
}

TEST(GoToPoint, RunningPlayerCorrectsCourseByDashDirectionNotATurn) {
  // Running along +x at full speed, the target 12 m ahead and 1.5 m to the side (about 7 degrees):
  // the fastest plan for a target that stays put turns first; go_to_point dashes, since the target
  // of a moving play moves as he goes and a turn there had been repeated every cycle.
  Sim sim;
  sim.self.body = 0.0;
  sim.self.vel = Vec2(0.95, 0.0);
  const Vec2 target(12.0, 1.5);
  physics::ReachOptions strict;
  strict.tolerance = 0.5;
  const auto fastest = physics::plan_reach(sim.sp, sim.type, sim.self, target, strict);
  ASSERT_GT(fastest.cycles, 0);
  EXPECT_EQ(fastest.first.action, physics::BodyAction::kTurn);
  const auto c = go_to_point(sim.ctx(), target, 0.5);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, rcss::CommandKind::kDash);
  // At most kGoToTurnSlack cycles slower than the turning plan, and exactly as predicted.
  const int predicted = go_to_point_cycles(sim.ctx(), target, 0.5);
  EXPECT_LE(predicted, fastest.cycles + kGoToTurnSlack);
  EXPECT_EQ(run_go_to(sim, target, 0.5), predicted);
}

TEST(GoToPoint, NoSideStepForAFewMetresWhereATurnIsFaster) {
  // At rest, the target 4 m straight to his right: turning first is the fastest plan; the slack
  // is for course corrections, not for side-stepping at the side-dash rate.
  Sim sim;
  sim.self.body = 0.0;
  const Vec2 target(0.0, 4.0);
  physics::ReachOptions strict;
  strict.tolerance = 0.5;
  const auto fastest = physics::plan_reach(sim.sp, sim.type, sim.self, target, strict);
  ASSERT_EQ(fastest.first.action, physics::BodyAction::kTurn);
  physics::ReachOptions loose = strict;
  loose.turn_slack = 3;
  loose.turn_slack_max_dir = 180.0;  // side-steps allowed: the side dash is within 3 cycles
  EXPECT_EQ(physics::plan_reach(sim.sp, sim.type, sim.self, target, loose).first.action, physics::BodyAction::kDash);
  const auto c = go_to_point(sim.ctx(), target, 0.5);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, rcss::CommandKind::kTurn);
}

TEST(GoToPoint, TheHorizonBoundSkipsOnlyWhatCannotBeReached) {
  // With the horizon cut to n cycles, a target just within reach of n full dashes is still
  // planned, and one beyond what the speed cap allows in n cycles is not (-1, then the greedy
  // step); low power shrinks what is within reach.
  Sim sim;
  sim.self.body = 0.0;
  physics::ReachOptions opt;
  opt.tolerance = 0.5;
  opt.max_cycles = 12;
  // Where 12 full dashes straight ahead take him.
  Sim run = sim;
  for (int i = 0; i < 12; ++i) run.step(rcss::cmd::dash(100.0));
  const double reach12 = run.self.pos.x();
  EXPECT_EQ(physics::plan_reach(sim.sp, sim.type, sim.self, Vec2(reach12, 0.0), opt).cycles, 12);
  EXPECT_EQ(physics::plan_reach(sim.sp, sim.type, sim.self, Vec2(12 * sim.type.player_speed_max + 1.0, 0.0), opt).cycles, -1);
  opt.max_power = 20.0;  // the reserve's power: a far spot is out of the horizon
  EXPECT_EQ(physics::plan_reach(sim.sp, sim.type, sim.self, Vec2(reach12, 0.0), opt).cycles, -1);
  // ... and go_to_point still heads there.
  const auto c = go_to_point(sim.ctx(), Vec2(30.0, 0.0), 0.5, 20.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, rcss::CommandKind::kDash);
}

TEST(Stop, OneDashCancelsAModerateVelocity) {
  Sim sim;
  sim.self.vel = Vec2(0.3, 0.1);
  sim.self.body = 30;
  sim.step(stop(sim.ctx()));
  // Only the 1-degree dash direction step is left over.
  EXPECT_LT(sim.self.vel.norm(), 0.32 * std::sin(0.5 * geom::kDeg2Rad) * sim.type.player_decay + 1e-9);
  EXPECT_FALSE(stop(sim.ctx()));
}

TEST(Face, PointAndDirection) {
  Sim sim;
  sim.self.body = -100;
  const Vec2 p(5, 5);
  sim.step(face_point(sim.ctx(), p));
  EXPECT_NEAR(geom::angle_diff_deg(sim.self.body, 45.0), 0.0, 1e-6);
  EXPECT_FALSE(face_point(sim.ctx(), p));
  // At speed a half turn takes several cycles, each the largest the inertia allows.
  sim.self.vel = Vec2(0.8, 0);
  sim.self.body = 0;
  int n = 0;
  while (auto c = face_direction(sim.ctx(), 180.0)) {
    sim.step(c);
    ASSERT_LT(++n, 10);
  }
  EXPECT_GT(n, 1);
  EXPECT_NEAR(std::fabs(geom::angle_diff_deg(sim.self.body, 180.0)), 0.0, 1.0);
}

TEST(TurnNeck, HeadEndsUpOnTheTarget) {
  Sim sim;
  sim.self.body = 0;
  sim.self.neck = 30;
  const Vec2 p(3, -3);  // -45 degrees
  sim.step(std::vector<rcss::Command>{*turn_neck_to(sim.ctx(), p, sim.self.body)});
  EXPECT_NEAR(sim.self.neck, -45.0, 1e-6);
  // Out of the neck's range: clamped to the limit.
  EXPECT_NEAR(sim.self.neck + 0, -45.0, 1e-6);
  const auto back = turn_neck_to(sim.ctx(), Vec2(-3, 0.1), sim.self.body);
  ASSERT_TRUE(back);
  sim.step(std::vector<rcss::Command>{*back});
  EXPECT_DOUBLE_EQ(sim.self.neck, 90.0);
}

TEST(Stamina, PowerKeepsTheRecoveryThreshold) {
  Sim sim;
  EXPECT_DOUBLE_EQ(sustainable_dash_power(sim.ctx(), 100), 100.0);
  sim.self.stamina = 2500;
  const double p = sustainable_dash_power(sim.ctx(), 100);
  EXPECT_LT(p, 100.0);
  EXPECT_DOUBLE_EQ(sustainable_dash_power(sim.ctx(), 100, true), 2500.0 - 2401.0);  // urgent: all that is above the threshold
  // An urgent dash uses what is left above the threshold, but does not cross it.
  {
    Sim urgent;
    urgent.self.stamina = 2450;
    EXPECT_LT(sustainable_dash_power(urgent.ctx(), 100, true), 100.0);
    for (int i = 0; i < 300; ++i) {
      urgent.step(rcss::cmd::dash(sustainable_dash_power(urgent.ctx(), 100, true)));
      ASSERT_GT(urgent.self.stamina, urgent.sp.recover_dec_thr * urgent.sp.stamina_max);
    }
    EXPECT_DOUBLE_EQ(urgent.self.recovery, 1.0);
  }
  // Dashing at that power every cycle never drops below the threshold.
  for (int i = 0; i < 300; ++i) {
    const double pw = sustainable_dash_power(sim.ctx(), 100);
    sim.step(rcss::cmd::dash(pw));
    ASSERT_GT(sim.self.stamina, sim.sp.recover_dec_thr * sim.sp.stamina_max);
  }
  EXPECT_DOUBLE_EQ(sim.self.recovery, 1.0);
  // Little capacity left late in the half: the power is rationed.
  sim.self.stamina = 8000;
  sim.self.capacity = 100;
  SkillContext late = sim.ctx();
  late.cycles_left_in_half = 1000;
  EXPECT_LT(sustainable_dash_power(late, 100), 100.0);
}

TEST(Stamina, TheReserveHoldsBackMovesThatCanWaitUntilTheStaminaIsBack) {
  StaminaReserve reserve;
  reserve.update(6000, 8000);
  EXPECT_FALSE(reserve.recovering());
  reserve.update(3900, 8000);  // below half: hold back
  EXPECT_TRUE(reserve.recovering());
  reserve.update(5000, 8000);  // climbing, not yet at 70 %
  EXPECT_TRUE(reserve.recovering());
  reserve.update(5700, 8000);
  EXPECT_FALSE(reserve.recovering());
  // Holding back, a move that can wait dashes at half a cycle's recovery: the stamina climbs
  // back while he keeps dashing every cycle; an urgent run still gets full power.
  Sim sim;
  sim.self.stamina = 3900;
  EXPECT_DOUBLE_EQ(sustainable_dash_power(sim.ctx(), 100, false, true), 0.5 * sim.type.stamina_inc_max);
  EXPECT_DOUBLE_EQ(sustainable_dash_power(sim.ctx(), 100, true, true), 100.0);
  EXPECT_GT(sustainable_dash_power(sim.ctx(), 100, false, false), sim.type.stamina_inc_max);
  for (int i = 0; i < 100; ++i) sim.step(rcss::cmd::dash(sustainable_dash_power(sim.ctx(), 100, false, true)));
  EXPECT_GT(sim.self.stamina, 3900 + 100 * 0.4 * sim.type.stamina_inc_max);
}

}  // namespace
}  // namespace parallax::skills
