// Movement skills; see movement.h.
#include "skills/movement.h"

#include <algorithm>
#include <cmath>

#include "physics/reach.h"

namespace parallax::skills {

using namespace physics;

rcss::Command to_command(const PlayerCommand& c) {
  if (c.action == BodyAction::kTurn) return rcss::cmd::turn(c.moment);
  if (c.dir == 0.0) return rcss::cmd::dash(c.power);
  return rcss::cmd::dash(c.power, c.dir);
}

std::optional<rcss::Command> go_to_point(const SkillContext& ctx, const Vec2& target,
                                         double tolerance, double max_power) {
  ReachOptions opt;
  opt.tolerance = tolerance;
  opt.max_power = max_power;
  opt.turn_slack = kGoToTurnSlack;
  opt.max_cycles = kGoToHorizon;
  const ReachPlan p = plan_reach(ctx.sp, ctx.type, ctx.self, target, opt);
  if (p.cycles == 0) return std::nullopt;
  // Out of range: still head there the forward way.
  const PlayerCommand c = p.cycles > 0 ? p.first
                                       : reach_command(ctx.sp, ctx.type, ctx.self, target,
                                                       ReachMode::kAuto, opt);
  return to_command(c);
}

int go_to_point_cycles(const SkillContext& ctx, const Vec2& target, double tolerance, double max_power) {
  ReachOptions opt;
  opt.tolerance = tolerance;
  opt.max_power = max_power;
  opt.turn_slack = kGoToTurnSlack;
  opt.max_cycles = kGoToHorizon;
  return replanned_reach_cycles(ctx.sp, ctx.type, ctx.self, target, opt);
}

std::optional<rcss::Command> stop(const SkillContext& ctx) {
  const Vec2 v = ctx.self.vel;
  if (v.norm() < 1e-3) return std::nullopt;
  // The velocity before decay is what the next step adds; a dash against it can cancel it.
  const Vec2 want = -v;
  const double dir = clamp_dash_dir(ctx.sp, geom::angle_diff_deg(geom::dir_deg(want), ctx.self.body));
  const double along = std::max(0.0, want.dot(geom::polar(1.0, ctx.self.body + dir)));
  const double power = std::clamp(dash_power_for_accel(ctx.sp, ctx.type, ctx.self, along, dir), 0.0,
                                  ctx.sp.max_dash_power);
  return rcss::cmd::dash(power, dir);
}

std::optional<rcss::Command> face_direction(const SkillContext& ctx, double dir, double tolerance_deg) {
  const double rel = geom::angle_diff_deg(dir, ctx.self.body);
  if (std::fabs(rel) <= tolerance_deg) return std::nullopt;
  return rcss::cmd::turn(std::clamp(turn_moment_for(ctx.type, ctx.self.vel, rel), ctx.sp.minmoment,
                                    ctx.sp.maxmoment));
}

std::optional<rcss::Command> face_point(const SkillContext& ctx, const Vec2& point, double tolerance_deg) {
  const Vec2 next = ctx.self.pos + ctx.self.vel;
  return face_direction(ctx, geom::dir_deg(point - next), tolerance_deg);
}

std::optional<rcss::Command> turn_neck_to(const SkillContext& ctx, const Vec2& point, double next_body) {
  const Vec2 next = ctx.self.pos + ctx.self.vel;
  const double want = std::clamp(geom::angle_diff_deg(geom::dir_deg(point - next), next_body),
                                 ctx.sp.minneckang, ctx.sp.maxneckang);
  const double moment = want - ctx.self.neck;
  if (std::fabs(moment) < 0.5) return std::nullopt;
  return rcss::cmd::turn_neck(moment);
}

void StaminaReserve::update(double stamina, double stamina_max) {
  if (stamina < kReserveOn * stamina_max) recovering_ = true;
  if (stamina > kReserveOff * stamina_max) recovering_ = false;
}

double sustainable_dash_power(const SkillContext& ctx, double wanted, bool urgent, bool recovering) {
  const auto& sp = ctx.sp;
  const PlayerState& s = ctx.self;
  double power = std::clamp(wanted, 0.0, sp.max_dash_power);
  const double inc = s.recovery * ctx.type.stamina_inc_max;  // what one cycle gives back
  if (recovering && !urgent) power = std::min(power, 0.5 * inc);
  // Below recover_dec_thr recovery drops for good: only go there when it matters now.
  const double floor = sp.recover_dec_thr * sp.stamina_max + sp.max_dash_power;
  if (!urgent && s.stamina - power < floor) power = std::clamp(s.stamina - floor + inc, 0.0, power);
  // Urgent dashes too stop short of the threshold itself: in measured matches the defenders'
  // urgent runs had left their recovery at 0.5 by the half's end (it falls by recover_dec each
  // cycle spent below, for the rest of the half).
  const double threshold = sp.recover_dec_thr * sp.stamina_max + 1.0;
  if (urgent && s.stamina - power < threshold) power = std::clamp(s.stamina - threshold, 0.0, power);
  // Capacity: what is left to recover this half (plus the stamina above the floor), spread over
  // the cycles left. A field player dashes in about half of the cycles, hence the factor 2.
  if (sp.stamina_capacity >= 0.0 && ctx.cycles_left_in_half > 0) {
    const double budget = (std::max(0.0, s.stamina - floor) + s.capacity) / ctx.cycles_left_in_half;
    if (!urgent && budget < inc) power = std::min(power, std::max(budget, 0.0) * 2.0);
  }
  return power;
}

}  // namespace parallax::skills
