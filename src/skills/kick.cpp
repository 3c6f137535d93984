// Kick planning; see kick.h. A small search over where the ball should be after each
// intermediate kick (a ring of points around our next position), scored by the final velocity.
#include "skills/kick.h"

#include <algorithm>
#include <cmath>

#include "physics/ball_model.h"

namespace parallax::skills {

using namespace physics;

std::optional<rcss::Command> KickPlan::first() const {
  if (kicks.empty()) return std::nullopt;
  return rcss::cmd::kick(kicks.front().power, kicks.front().dir);
}

namespace {

struct Search {
  const SkillContext& ctx;
  const KickOptions& opt;
  Vec2 target;

  // The best single kick from (p, b): the needed acceleration, cut to what this kick can give.
  KickPlan single(const PlayerState& p, const BallState& b) const {
    KickPlan plan;
    const double rate = kick_rate(ctx.sp, ctx.type, p, b.pos);
    if (rate <= 0.0) return plan;
    const double amax = std::min(rate * ctx.sp.maxpower, ctx.sp.ball_accel_max);
    Vec2 a = target - b.vel;
    if (a.norm() > amax) a *= amax / a.norm();
    KickStep k;
    k.power = std::min(a.norm() / rate, ctx.sp.maxpower);
    k.dir = geom::angle_diff_deg(geom::dir_deg(a), p.body);
    const Vec2 accel = kick_accel(ctx.sp, ctx.type, p, b, k.power, k.dir);
    k.ball_vel_after = ball_velocity_before_noise(ctx.sp, b.vel, accel);
    k.ball_pos_after = b.pos + k.ball_vel_after;
    plan.kicks.push_back(k);
    plan.achieved = k.ball_vel_after;
    plan.error = (plan.achieved - target).norm();
    plan.ok = plan.error <= opt.tolerance;
    return plan;
  }

  bool safe_from_opponents(const Vec2& q) const {
    for (const Opponent& o : ctx.opponents)
      if ((q - o.pos).norm() < o.kickable_area + opt.opponent_reach) return false;
    return true;
  }

  // Points where the ball may rest between kicks, around the player's next position.
  std::vector<Vec2> waypoints(const PlayerState& next) const {
    const double inner = ctx.type.player_size + ctx.sp.ball_size + opt.safety_margin;
    const double outer = ctx.type.kickable_area(ctx.sp) - opt.safety_margin;
    std::vector<Vec2> pts;
    for (int ri = 0; ri < 3; ++ri) {
      const double r = inner + (outer - inner) * ri / 2.0;
      for (int ai = 0; ai < 24; ++ai) {
        const Vec2 q = next.pos + geom::polar(r, next.body + ai * 15.0);
        if (safe_from_opponents(q)) pts.push_back(q);
      }
    }
    return pts;
  }

  KickPlan best(const PlayerState& p, const BallState& b, int kicks_left) const {
    KickPlan one = single(p, b);
    if (one.ok || kicks_left <= 1 || one.kicks.empty()) return one;
    KickPlan best_plan = one;
    PlayerState next = p;  // we do not dash while kicking: the body just drifts
    next.pos = p.pos + p.vel;
    next.vel = p.vel * ctx.type.player_decay;
    const double rate = kick_rate(ctx.sp, ctx.type, p, b.pos);
    const double amax = std::min(rate * ctx.sp.maxpower, ctx.sp.ball_accel_max);
    for (const Vec2& q : waypoints(next)) {
      const Vec2 a = q - b.pos - b.vel;
      if (a.norm() > amax || (b.vel + a).norm() > ctx.sp.ball_speed_max) continue;
      KickStep k;
      k.power = a.norm() / rate;
      k.dir = geom::angle_diff_deg(geom::dir_deg(a), p.body);
      k.ball_vel_after = b.vel + a;
      k.ball_pos_after = q;
      const BallState nb{q, k.ball_vel_after * ctx.sp.ball_decay};
      KickPlan rest = best(next, nb, kicks_left - 1);
      if (rest.kicks.empty()) continue;
      // Fewer kicks win among plans that are ok; otherwise the smaller error.
      const bool better = (rest.ok && !best_plan.ok) ||
                          (rest.ok == best_plan.ok &&
                           (rest.ok ? rest.kicks.size() + 1 < best_plan.kicks.size()
                                    : rest.error < best_plan.error - 1e-9));
      if (!better) continue;
      rest.kicks.insert(rest.kicks.begin(), k);
      best_plan = rest;
      if (best_plan.ok && best_plan.kicks.size() == 2) break;  // cannot do better than this level
    }
    return best_plan;
  }
};

}  // namespace

KickPlan plan_kick(const SkillContext& ctx, const Vec2& target_vel, const KickOptions& opt) {
  Vec2 t = target_vel;
  if (t.norm() > ctx.sp.ball_speed_max) t *= ctx.sp.ball_speed_max / t.norm();
  const Search s{ctx, opt, t};
  KickPlan p = s.best(ctx.self, ctx.ball, std::clamp(opt.max_kicks, 1, 3));
  p.error = (p.achieved - target_vel).norm();
  p.ok = p.error <= opt.tolerance;
  return p;
}

std::optional<rcss::Command> kick_to_velocity(const SkillContext& ctx, const Vec2& target_vel,
                                              const KickOptions& opt) {
  return plan_kick(ctx, target_vel, opt).first();
}

std::optional<rcss::Command> stop_ball(const SkillContext& ctx) {
  KickOptions one;
  one.max_kicks = 1;
  return plan_kick(ctx, Vec2::Zero(), one).first();
}

KickPlan fastest_kick(const SkillContext& ctx, double dir, const KickOptions& opt) {
  return plan_kick(ctx, geom::polar(ctx.sp.ball_speed_max, dir), opt);
}

namespace {
// Our ball velocity's error, as a share of its speed, that a hold allows for.
constexpr double kHoldVelocityError = 0.1;
// A held ball stays at least this far inside the kickable area, noise counted.
constexpr double kHoldEdgeMargin = 0.05;
// A spot the noise may carry out of reach ranks below every spot it cannot.
constexpr double kHoldUnsafe = 100.0;
}  // namespace

std::optional<rcss::Command> hold_ball(const SkillContext& ctx, const KickOptions& opt) {
  const PlayerState& p = ctx.self;
  const double rate = kick_rate(ctx.sp, ctx.type, p, ctx.ball.pos);
  if (rate <= 0.0) return std::nullopt;
  const double amax = std::min(rate * ctx.sp.maxpower, ctx.sp.ball_accel_max);
  const Vec2 next = p.pos + p.vel;
  const double inner = ctx.type.player_size + ctx.sp.ball_size + opt.safety_margin;
  const double outer = ctx.type.kickable_area(ctx.sp) - opt.safety_margin;
  const double reach = ctx.type.kickable_area(ctx.sp) - kHoldEdgeMargin;  // noise counted
  double best_score = -1e9;
  Vec2 best_a = Vec2::Zero();
  bool found = false;
  for (int ri = 0; ri < 3; ++ri) {
    const double r = inner + (outer - inner) * ri / 2.0;
    for (int ai = 0; ai < 36; ++ai) {
      const Vec2 q = next + geom::polar(r, p.body + ai * 10.0);
      const Vec2 a = q - ctx.ball.pos - ctx.ball.vel;
      if (a.norm() > amax) continue;
      double nearest = 1e9;
      for (const Opponent& o : ctx.opponents) nearest = std::min(nearest, (q - o.pos).norm() - o.kickable_area);
      // Far from the nearest opponent first; then a gentle kick (less noise, ball stays calm)
      // and a spot in front where the next kick is strong.
      const double front = std::cos(geom::angle_diff_deg(ai * 10.0, 0.0) * geom::kDeg2Rad);
      double score = std::min(nearest, 5.0) * 10.0 - a.norm() + 0.2 * front;
      // The spot must leave room for what moves the ball off it: this kick's noise disc, the
      // ball's own noise on the step (ball_rand per axis of its new speed) and our error on a
      // moving ball's velocity. Holds of a ball moving at 0.6 m a cycle or more had left it
      // outside our kickable area a third of the time (s20e), and the next kick failed.
      const double spread = kick_max_rand(ctx.sp, ctx.type, p, ctx.ball, a.norm() / rate) +
                            ctx.sp.ball_rand * std::sqrt(2.0) * (ctx.ball.vel + a).norm() +
                            kHoldVelocityError * ctx.ball.vel.norm();
      if (r + spread > reach) score -= kHoldUnsafe;
      if (score > best_score) {
        best_score = score;
        best_a = a;
        found = true;
      }
    }
  }
  if (!found) return stop_ball(ctx);
  return rcss::cmd::kick(best_a.norm() / rate, geom::angle_diff_deg(geom::dir_deg(best_a), p.body));
}

}  // namespace parallax::skills
