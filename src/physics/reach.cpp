// Reach planning; see reach.h.
#include "physics/reach.h"

#include <algorithm>
#include <cmath>

namespace parallax::physics {

using geom::kRad2Deg;

PlayerCommand reach_command(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                            const Vec2& target, ReachMode mode, const ReachOptions& opt) {
  PlayerCommand cmd;
  const Vec2 next = s.pos + s.vel;  // where inertia alone takes us
  const Vec2 d = target - next;
  const double dist = d.norm();
  const double rel = geom::angle_diff_deg(geom::dir_deg(d), s.body);
  // The largest heading error whose dash line still passes within the tolerance; near the
  // target any direction will do, since the dash itself can be aimed with its direction.
  const double allowed = dist <= opt.tolerance ? 180.0 : std::asin(opt.tolerance / dist) * kRad2Deg;
  bool turn = mode != ReachMode::kOmniDash && std::fabs(rel) > std::max(allowed, 0.5 * sp.dash_angle_step);
  if (turn && mode == ReachMode::kAuto) {
    // A turn costs a whole cycle; skip it when a dash in that direction keeps most of its rate
    // or the target is so close that one or two dashes get there anyway.
    const double a = std::fabs(rel);
    turn = !(a <= 35.0 || a >= 150.0 || dist <= 1.2);
  }
  if (turn) {
    cmd.action = BodyAction::kTurn;
    cmd.moment = std::clamp(turn_moment_for(type, s.vel, rel), sp.minmoment, sp.maxmoment);
    return cmd;
  }
  // Aim the dash: straight at the target loses some dash rate, straight ahead loses some aim;
  // try a few directions in between and keep the one that ends closest.
  const double aim = mode == ReachMode::kTurnThenDash ? std::clamp(rel, -allowed, allowed) : rel;
  double best_dist = 1e18;
  double last_dir = 1e9;
  for (double f : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    const double dir = clamp_dash_dir(sp, aim * f);
    if (dir == last_dir) continue;  // the same dash as the last one tried (a small aim rounds alike)
    last_dir = dir;
    const Vec2 u = geom::polar(1.0, s.body + dir);
    const double along = std::max(0.0, d.dot(u));  // power to land on the target, not past it
    const double power = std::clamp(dash_power_for_accel(sp, type, s, along, dir), 0.0, opt.max_power);
    const Vec2 v1 = velocity_before_noise(sp, type, s.vel, dash_accel(sp, type, s, power, dir, u));
    // Arriving now beats everything; otherwise judge by where momentum carries us next cycle,
    // so that a greedy step does not give up speed for aim.
    const Vec2 p1 = s.pos + v1;
    const double now = (p1 - target).norm();
    const double end = now <= opt.tolerance ? now - 1e3 : (p1 + v1 * type.player_decay - target).norm();
    if (end < best_dist - 1e-9) {
      best_dist = end;
      cmd.action = BodyAction::kDash;
      cmd.power = power;
      cmd.dir = dir;
    }
  }
  return cmd;
}

namespace {
void count(ReachPlan& p, const PlayerCommand& c) {
  if (c.action == BodyAction::kTurn) ++p.turns;
  if (c.action == BodyAction::kDash) ++p.dashes;
}
}  // namespace

ReachPlan simulate_reach(const ServerParams& sp, const PlayerType& type, const PlayerState& s0,
                         const Vec2& target, ReachMode mode, const ReachOptions& opt) {
  ReachPlan plan;
  plan.mode = mode;
  if ((s0.pos - target).norm() <= opt.tolerance) {
    plan.cycles = 0;
    return plan;
  }
  // No step can cover more than the speed cap, nor more than the current speed plus a full dash
  // or the speed full dashes settle at: beyond that many steps, nothing to simulate. (A live
  // profile had 40 % of a player's time here: low-power moves to far spots ran all three modes
  // for the whole horizon before falling back to the greedy step.)
  const double accel = std::fabs(s0.effort * opt.max_power * type.dash_power_rate);
  const double step_max =
      std::min(type.player_speed_max, std::max(s0.vel.norm() + accel, accel / (1.0 - type.player_decay)));
  const double gap = (s0.pos - target).norm() - opt.tolerance;
  if (step_max <= 1e-9 || gap > step_max * opt.max_cycles + 1e-6) return plan;
  PlayerState s = s0;
  for (int n = 1; n <= opt.max_cycles; ++n) {
    const PlayerCommand c = reach_command(sp, type, s, target, mode, opt);
    if (n == 1) plan.first = c;
    count(plan, c);
    s = step_player(sp, type, s, c);
    if ((s.pos - target).norm() <= opt.tolerance) {
      plan.cycles = n;
      return plan;
    }
  }
  return plan;
}

ReachPlan plan_reach(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                     const Vec2& target, const ReachOptions& opt) {
  ReachPlan best, best_dash;
  for (ReachMode m : {ReachMode::kTurnThenDash, ReachMode::kOmniDash, ReachMode::kAuto}) {
    const ReachPlan p = simulate_reach(sp, type, s, target, m, opt);
    if (p.cycles >= 0 && (best.cycles < 0 || p.cycles < best.cycles)) best = p;
    // Course corrections only: a side-step kept up while its target moves along stays at the
    // side-dash rate (a marker next to a runner), where one turn would have let him run.
    if (p.cycles >= 0 && p.first.action == BodyAction::kDash && std::fabs(p.first.dir) <= opt.turn_slack_max_dir &&
        (best_dash.cycles < 0 || p.cycles < best_dash.cycles))
      best_dash = p;
  }
  // A turn pays only if the target stays put (ReachOptions::turn_slack).
  if (opt.turn_slack > 0 && best.cycles > 0 && best.first.action == BodyAction::kTurn && best_dash.cycles >= 0 &&
      best_dash.cycles <= best.cycles + opt.turn_slack)
    return best_dash;
  return best;
}

int replanned_reach_cycles(const ServerParams& sp, const PlayerType& type, const PlayerState& s0,
                           const Vec2& target, const ReachOptions& opt) {
  PlayerState s = s0;
  for (int n = 0; n <= opt.max_cycles; ++n) {
    const ReachPlan p = plan_reach(sp, type, s, target, opt);
    if (p.cycles == 0) return n;
    const PlayerCommand c = p.cycles > 0 ? p.first : reach_command(sp, type, s, target, ReachMode::kAuto, opt);
    s = step_player(sp, type, s, c);
  }
  return -1;
}

bool reach_in_exactly(const ServerParams& sp, const PlayerType& type, const PlayerState& s0,
                      const Vec2& target, ReachMode mode, const ReachOptions& opt, int n,
                      ReachPlan* out) {
  ReachPlan plan;
  plan.mode = mode;
  PlayerState s = s0;
  for (int k = 1; k <= n; ++k) {
    const PlayerCommand c = reach_command(sp, type, s, target, mode, opt);
    if (k == 1) plan.first = c;
    count(plan, c);
    s = step_player(sp, type, s, c);
  }
  const bool ok = (s.pos - target).norm() <= opt.tolerance;
  plan.cycles = ok ? n : -1;
  if (out) *out = plan;
  return ok;
}

Vec2 drift_pos(const PlayerType& type, const PlayerState& s, int n) {
  const double d = type.player_decay;
  return s.pos + s.vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

}  // namespace parallax::physics
