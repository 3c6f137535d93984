// Player step functions; see player_model.h. Formulas follow rcssserver 19's Player/Leg code.
#include "physics/player_model.h"

#include <algorithm>
#include <cmath>

namespace parallax::physics {

using geom::kDeg2Rad;
using geom::kRad2Deg;

double clamp_dash_power(const ServerParams& sp, double power) {
  return std::clamp(power, sp.min_dash_power, sp.max_dash_power);
}

double clamp_dash_dir(const ServerParams& sp, double dir) {
  double d = std::clamp(dir, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= 1e-10) d = sp.dash_angle_step * std::rint(d / sp.dash_angle_step);
  return d;
}

double dash_dir_rate(const ServerParams& sp, double dir) {
  const double a = std::fabs(dir);
  const double rate =
      a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
               : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

namespace {

// One leg's acceleration from the stamina it was granted (Leg::calcDashAccel).
// `unit`, when given, is polar(1, s.body + leg.dir): mag * unit is polar(mag, ...) exactly.
Vec2 leg_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
               const LegDash& leg, double consumed, const Vec2* unit = nullptr) {
  const double power = clamp_dash_power(sp, leg.power < 0.0 ? -consumed : consumed * 2.0);
  const double mag = std::fabs(s.effort * power * dash_dir_rate(sp, leg.dir) * type.dash_power_rate);
  Vec2 a = unit ? Vec2(mag * unit->x(), mag * unit->y()) : geom::polar(mag, s.body + leg.dir);
  return power < 0.0 ? Vec2(-a) : a;
}

// Stamina taken by a dash of both legs alike (dash_effect's `consumed`).
double both_legs_consumed(const ServerParams& sp, const PlayerType& type, const PlayerState& s, double power) {
  const double p = clamp_dash_power(sp, power);
  const double per_leg = p < 0.0 ? -p : p * 0.5;
  if (2.0 * per_leg < 1e-5) return 0.0;
  return std::min(2.0 * per_leg, s.stamina + type.extra_stamina);
}

}  // namespace

DashEffect dash_effect(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                       std::optional<LegDash> left, std::optional<LegDash> right) {
  DashEffect out;
  LegDash l{0.0, 0.0}, r{0.0, 0.0};
  if (left) l = {clamp_dash_power(sp, left->power), clamp_dash_dir(sp, left->dir)};
  if (right) r = {clamp_dash_power(sp, right->power), clamp_dash_dir(sp, right->dir)};
  double lc = l.power < 0.0 ? -l.power : l.power * 0.5;
  double rc = r.power < 0.0 ? -r.power : r.power * 0.5;
  const double total_wanted = lc + rc;
  if (total_wanted < 1e-5) return out;  // a zero dash still uses the cycle but does nothing
  const double total = std::min(total_wanted, s.stamina + type.extra_stamina);
  lc = total * lc / total_wanted;
  rc = total * rc / total_wanted;
  const Vec2 al = leg_accel(sp, type, s, l, lc);
  const Vec2 ar = leg_accel(sp, type, s, r, rc);
  out.accel = (al + ar) / 2.0;
  out.consumed = total;
  const Vec2 b = geom::polar(1.0, s.body);
  const double vl = b.dot(s.vel + al), vr = b.dot(s.vel + ar);
  out.omega_deg = (vl - vr) / (type.player_size * 2.0) * kRad2Deg;
  out.rotates = left.has_value();
  return out;
}

DashEffect dash_effect(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                       double power, double dir) {
  return dash_effect(sp, type, s, LegDash{power, dir}, LegDash{power, dir});
}

namespace {
Vec2 both_legs_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s, double power,
                     double dir, const Vec2* unit) {
  // dash_effect with both legs alike, without the second leg and the rotation it does not
  // need: the planners call this in their inner loops (a live player's profile had a third of
  // its time in dash simulation). The same numbers, bit for bit (physics test).
  const LegDash leg{clamp_dash_power(sp, power), clamp_dash_dir(sp, dir)};
  const double per_leg = leg.power < 0.0 ? -leg.power : leg.power * 0.5;
  if (2.0 * per_leg < 1e-5) return Vec2::Zero();
  const double total = std::min(2.0 * per_leg, s.stamina + type.extra_stamina);
  return leg_accel(sp, type, s, leg, total * per_leg / (2.0 * per_leg), unit);
}
}  // namespace

Vec2 dash_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s, double power,
                double dir) {
  return both_legs_accel(sp, type, s, power, dir, nullptr);
}

Vec2 dash_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s, double power,
                double dir, const Vec2& unit) {
  return both_legs_accel(sp, type, s, power, dir, &unit);
}

double dash_power_for_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                            double accel, double dir) {
  const double per_power = s.effort * dash_dir_rate(sp, clamp_dash_dir(sp, dir)) * type.dash_power_rate;
  return per_power > 0.0 ? accel / per_power : 0.0;
}

double turn_angle(const ServerParams& sp, const PlayerType& type, const Vec2& vel, double moment) {
  return std::clamp(moment, sp.minmoment, sp.maxmoment) / (1.0 + type.inertia_moment * vel.norm());
}

double turn_moment_for(const PlayerType& type, const Vec2& vel, double angle) {
  return angle * (1.0 + type.inertia_moment * vel.norm());
}

double max_turn_angle(const ServerParams& sp, const PlayerType& type, const Vec2& vel) {
  return turn_angle(sp, type, vel, sp.maxmoment);
}

double neck_after(const ServerParams& sp, double neck, double moment) {
  return std::clamp(neck + std::clamp(moment, sp.minneckmoment, sp.maxneckmoment), sp.minneckang,
                    sp.maxneckang);
}

void update_stamina(const ServerParams& sp, const PlayerType& type, PlayerState& s) {
  const double max = sp.stamina_max;
  if (s.stamina <= sp.recover_dec_thr * max) {
    if (s.recovery > sp.recover_min) s.recovery -= sp.recover_dec;
    s.recovery = std::max(s.recovery, sp.recover_min);
  }
  if (s.stamina <= sp.effort_dec_thr * max) {
    if (s.effort > type.effort_min) s.effort -= sp.effort_dec;
    s.effort = std::max(s.effort, type.effort_min);
  }
  if (s.stamina >= sp.effort_inc_thr * max && s.effort < type.effort_max) {
    s.effort = std::min(s.effort + sp.effort_inc, type.effort_max);
  }
  double inc = std::min(s.recovery * type.stamina_inc_max, max - s.stamina);
  if (sp.stamina_capacity >= 0.0) inc = std::min(inc, s.capacity);
  s.stamina = std::min(s.stamina + inc, max);
  if (sp.stamina_capacity >= 0.0) s.capacity = std::max(0.0, s.capacity - inc);
}

Vec2 velocity_before_noise(const ServerParams& sp, const PlayerType& type, const Vec2& vel,
                           const Vec2& accel) {
  return accelerate(vel, accel, sp.player_accel_max, type.player_speed_max);
}

void move_player(const ServerParams& sp, const PlayerType& type, PlayerState& s, const Vec2& accel) {
  const Vec2 v = velocity_before_noise(sp, type, s.vel, accel);
  s.pos += v;
  s.vel = v * type.player_decay;
}

PlayerState step_player(const ServerParams& sp, const PlayerType& type, PlayerState s,
                        const PlayerCommand& cmd) {
  Vec2 accel = Vec2::Zero();
  if (cmd.action == BodyAction::kDash) {
    // Both legs alike: dash_effect's acceleration and stamina without its second leg and
    // rotation (bit for bit; the physics tests compare the two).
    accel = dash_accel(sp, type, s, cmd.power, cmd.dir);
    s.stamina = std::max(0.0, s.stamina - both_legs_consumed(sp, type, s, cmd.power));
  } else if (cmd.action == BodyAction::kTurn) {
    s.body = geom::normalize_deg(s.body + turn_angle(sp, type, s.vel, cmd.moment));
  }
  if (cmd.neck_moment) s.neck = neck_after(sp, s.neck, *cmd.neck_moment);
  move_player(sp, type, s, accel);
  update_stamina(sp, type, s);
  return s;
}

}  // namespace parallax::physics
