// Aiming a tackle by the ball race; see tackle.h.
#include "tactics/tackle.h"

#include <cmath>

#include "geom/angle.h"
#include "physics/ball_model.h"

namespace parallax::tactics {

TouchChoice best_touch(const RaceField& field, const HolderState& state, const std::vector<Vec2>& vels) {
  TouchChoice best;
  for (std::size_t i = 0; i < vels.size(); ++i) {
    const OnBallAction a = evaluate_touch(field, state, OnBallKind::kSpace, vels[i], -1);
    if (best.index < 0 || a.value > best.outcome.value) {
      best.index = static_cast<int>(i);
      best.outcome = a;
    }
  }
  return best;
}

Vec2 best_one_kick(const RaceField& field, const HolderState& state, OnBallAction* outcome, double step_deg) {
  std::vector<Vec2> vels;
  const int n = static_cast<int>(std::lround(360.0 / step_deg));
  for (int i = 0; i < n; ++i) {
    const double dir = -180.0 + step_deg * i;
    const double speed = one_kick_speed(*field.sp, state.ball_vel, state.kick_accel, dir);
    if (speed > 0.3) vels.push_back(geom::polar(speed, dir));
  }
  const TouchChoice c = best_touch(field, state, vels);
  if (c.index < 0) return Vec2::Zero();
  if (outcome) *outcome = c.outcome;
  return vels[static_cast<std::size_t>(c.index)];
}

TackleAim aim_tackle(const RaceField& field_in, int tackler, const physics::PlayerState& me,
                     const physics::BallState& ball, double max_rand, double step_deg) {
  const auto& sp = *field_in.sp;
  RaceField field = field_in;
  field.kick_noise = 0.5 * max_rand;  // its typical size, as for a kick
  HolderState state;
  state.holder = tackler;
  state.ball = ball.pos;
  state.ball_vel = ball.vel;
  state.body = me.body;
  std::vector<Vec2> vels;
  std::vector<double> angles;
  const int n = static_cast<int>(std::lround(360.0 / step_deg));
  for (int i = 0; i < n; ++i) {
    const double angle = -180.0 + step_deg * i;
    Vec2 vel = ball.vel + physics::tackle_accel(sp, me, ball, angle);
    if (vel.norm() > sp.ball_speed_max) vel *= sp.ball_speed_max / vel.norm();
    vels.push_back(vel);
    angles.push_back(angle);
  }
  const TouchChoice c = best_touch(field, state, vels);
  TackleAim aim;
  if (c.index < 0) return aim;
  aim.angle = angles[static_cast<std::size_t>(c.index)];
  aim.vel = vels[static_cast<std::size_t>(c.index)];
  aim.outcome = c.outcome;
  return aim;
}

}  // namespace parallax::tactics
