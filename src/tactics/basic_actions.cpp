#include "tactics/basic_actions.h"

#include <algorithm>
#include <cmath>

namespace parallax::tactics {

std::optional<rcss::Command> go_to(const world::WorldModel& wm, const Vec2& target,
                                   double arrive_dist, double power, double angle_tolerance) {
  const auto& self = wm.self();
  const Vec2 next = self.pos + self.vel;  // where inertia alone takes us
  const Vec2 to = target - next;
  const double d = to.norm();
  if (d < arrive_dist) return std::nullopt;
  const double diff = geom::angle_diff_deg(geom::dir_deg(to), self.body);
  // Far enough to be worth turning, or close but behind us.
  const double tol = std::max(angle_tolerance, geom::kRad2Deg * std::atan2(arrive_dist, d));
  if (std::fabs(diff) > tol) {
    const auto& type = wm.game().self_type();
    const double moment = diff * (1.0 + type.inertia_moment * self.vel.norm());
    return rcss::cmd::turn(std::clamp(moment, -180.0, 180.0));
  }
  // Do not overshoot a close target.
  const auto& type = wm.game().self_type();
  const double accel_needed = d * (1.0 - type.player_decay);
  const double full = power * type.dash_power_rate * self.effort;
  const double p = full > accel_needed && full > 0 ? power * accel_needed / full : power;
  return rcss::cmd::dash(std::clamp(p, 0.0, 100.0));
}

rcss::Command face(const world::WorldModel& wm, const Vec2& target) {
  const auto& self = wm.self();
  const double diff = geom::angle_diff_deg(geom::dir_deg(target - self.pos), self.body);
  const auto& type = wm.game().self_type();
  return rcss::cmd::turn(std::clamp(diff * (1.0 + type.inertia_moment * self.vel.norm()), -180.0,
                                    180.0));
}

rcss::Command kick_to(const world::WorldModel& wm, const Vec2& target, double speed) {
  const auto& self = wm.self();
  const auto& sp = wm.game().server();
  const auto& type = wm.game().self_type();
  const Vec2 ball_rel = wm.ball().pos - self.pos;
  // The ball must end with velocity v; kick accel = v - current velocity.
  const Vec2 wanted = geom::polar(speed, geom::dir_deg(target - wm.ball().pos));
  const Vec2 accel = wanted - wm.ball().vel;
  const double dir_diff = std::fabs(geom::angle_diff_deg(geom::dir_deg(ball_rel), self.body));
  const double dist_ball = std::max(0.0, ball_rel.norm() - type.player_size - sp.ball_size);
  const double rate = type.kick_power_rate *
                      (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / type.kickable_margin);
  const double power = rate > 0 ? accel.norm() / rate : 100.0;
  const double rel_dir = geom::angle_diff_deg(geom::dir_deg(accel), self.body);
  return rcss::cmd::kick(std::clamp(power, 0.0, 100.0), rel_dir);
}

Intercept estimate_intercept(const world::WorldModel& wm, const Vec2& player_pos,
                             double speed_max, int max_cycles) {
  Vec2 ball = wm.ball().pos;
  Vec2 vel = wm.ball().vel;
  const double decay = wm.game().server().ball_decay;
  const double reach = wm.game().self_type().kickable_area(wm.game().server());
  for (int t = 0; t <= max_cycles; ++t) {
    const double d = geom::dist(ball, player_pos);
    // Two cycles of turning and accelerating, then top speed.
    const double can_run = std::max(0.0, (t - 2) * speed_max) + reach;
    if (d <= can_run) return {t, ball};
    ball += vel;
    vel *= decay;
  }
  return {max_cycles, ball};
}

double stamina_aware_power(const world::WorldModel& wm, double wanted) {
  const auto& self = wm.self();
  const auto& sp = wm.game().server();
  // Below half stamina, dash only as hard as recovery refills; never fall under the effort
  // threshold, where effort starts to drop for good.
  const double low = sp.effort_dec_thr * sp.stamina_max + 300.0;
  if (self.stamina < low) return std::min(wanted, wm.game().self_type().stamina_inc_max * 1.0);
  if (self.stamina < 0.5 * sp.stamina_max) return std::min(wanted, 70.0);
  return wanted;
}

}  // namespace parallax::tactics
