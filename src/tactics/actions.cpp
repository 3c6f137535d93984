#include "tactics/actions.h"

#include <algorithm>

#include "skills/kick.h"
#include "skills/movement.h"
#include "tactics/skill_bridge.h"

namespace parallax::tactics {

std::optional<rcss::Command> go_to(const world::WorldModel& wm, const Vec2& target, double tol, double power) {
  return skills::go_to_point(make_skill_context(wm), target, tol, power);
}

rcss::Command face(const world::WorldModel& wm, const Vec2& target) {
  if (auto c = skills::face_point(make_skill_context(wm), target)) return *c;
  return rcss::cmd::turn(0);
}

rcss::Command kick_to(const world::WorldModel& wm, const Vec2& target, double speed, int max_kicks) {
  const Vec2 vel = geom::polar(speed, geom::dir_deg(target - wm.ball().pos));
  const auto ctx = make_skill_context(wm);
  skills::KickOptions opt;
  opt.max_kicks = std::max(1, max_kicks);
  if (auto c = skills::kick_to_velocity(ctx, vel, opt)) return *c;
  if (auto c = skills::fastest_kick(ctx, geom::dir_deg(vel), opt).first()) return *c;
  return rcss::cmd::kick(100, geom::angle_diff_deg(geom::dir_deg(vel), wm.self().body));
}

std::optional<rcss::Command> KickSequence::next(const world::WorldModel& wm, long now) {
  if (last_cycle != now - 1 || kicks_done >= planned) return std::nullopt;
  last_cycle = now;
  const int left = planned - kicks_done;
  ++kicks_done;
  return kick_to(wm, target, speed, left);
}

double pass_speed(const world::WorldModel& wm, double dist, double arrive, double max) {
  // Travelling d m with decay q from speed v leaves v - d (1 - q): v = arrive + d (1 - q).
  const double decay = wm.game().server().ball_decay;
  return std::min(max, arrive + dist * (1.0 - decay));
}

double dash_power(const world::WorldModel& wm, double wanted, bool urgent, bool recovering) {
  return skills::sustainable_dash_power(make_skill_context(wm), wanted, urgent, recovering);
}

}  // namespace parallax::tactics
