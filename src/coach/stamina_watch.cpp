#include "coach/stamina_watch.h"

#include <algorithm>
#include <cmath>

#include "physics/player_model.h"

namespace parallax::coach {

namespace {
// Changes of velocity below this are noise (player_rand makes up to 10 % of the speed).
constexpr double kNoiseAccel = 0.03;
}

double inferred_dash_power(const rcss::ServerParams& sp, const rcss::PlayerType& type, double effort,
                           const geom::Vec2& accel, double body, double speed_before) {
  // The movement noise (player_rand times the speed, on each axis) alone makes a change of this
  // size: below it there was no dash.
  const double a = accel.norm();
  if (a < kNoiseAccel + sp.player_rand * 0.5 * speed_before) return 0.0;
  const double dir = physics::clamp_dash_dir(sp, geom::normalize_deg(geom::dir_deg(accel) - body));
  const double rate = physics::dash_dir_rate(sp, dir);
  if (rate <= 1e-6) return 0.0;
  // Only the part along the dash direction: the noise across it would be charged as a dash.
  const double along = accel.dot(geom::polar(1.0, body + dir));
  return std::clamp(along / (type.dash_power_rate * std::max(effort, 0.1) * rate), 0.0, sp.max_dash_power);
}

void StaminaWatch::observe(const rcss::ServerParams& sp, int time, const SeenMate& mate, const rcss::PlayerType& type) {
  Mate& m = est_[index(mate.unum)];
  if (time <= m.time) return;
  if (m.time >= 0) {
    for (int t = m.time + 1; t < time; ++t) physics::update_stamina(sp, type, m.state);  // unseen: at rest
    const geom::Vec2 accel = mate.vel / type.player_decay - m.vel;
    // With the type's full effort, not the estimated one: a low estimate of effort would read a
    // dash as a stronger one and drain the estimate further (seen on recorded matches, where
    // fresh players were estimated empty).
    m.last_power = inferred_dash_power(sp, type, type.effort_max, accel, m.body, m.vel.norm() / type.player_decay);
    // A dash costs its power (both legs, forward; rcssserver player.cpp dash), at most what is
    // left with the extra stamina.
    m.state.stamina = std::max(0.0, m.state.stamina - std::min(m.last_power, m.state.stamina + type.extra_stamina));
    physics::update_stamina(sp, type, m.state);
  }
  m.time = time;
  m.vel = mate.vel;
  m.body = mate.body;
}

void StaminaWatch::recover_all(const rcss::ServerParams& sp, const rcss::PlayerType& type, int unum) {
  Mate& m = est_[index(unum)];
  m.state.stamina = sp.stamina_max;
  m.state.recovery = 1.0;
  m.state.effort = type.effort_max;
  m.state.capacity = sp.stamina_capacity;
}

}  // namespace parallax::coach
