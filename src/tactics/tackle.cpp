// Aiming a tackle by the ball race; see tackle.h.
#include "tactics/tackle.h"

#include <cmath>

#include "geom/angle.h"
#include "physics/ball_model.h"

namespace parallax::tactics {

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
  TackleAim best;
  bool any = false;
  const int n = static_cast<int>(std::lround(360.0 / step_deg));
  for (int i = 0; i < n; ++i) {
    const double angle = -180.0 + step_deg * i;
    const Vec2 accel = physics::tackle_accel(sp, me, ball, angle);
    Vec2 vel = ball.vel + accel;
    if (vel.norm() > sp.ball_speed_max) vel *= sp.ball_speed_max / vel.norm();
    const OnBallAction a = evaluate_touch(field, state, OnBallKind::kSpace, vel, -1);
    if (!any || a.value > best.outcome.value) {
      best.angle = angle;
      best.vel = vel;
      best.outcome = a;
      any = true;
    }
  }
  return best;
}

bool tackle_may_be_charged(const Vec2& tackler, const Vec2& ball, const Vec2& opp, std::optional<double> opp_body,
                           double opp_kickable, double sizes, double margin) {
  if (geom::dist(opp, ball) > opp_kickable + margin) return false;  // not his ball
  const Vec2 to_ball = ball - tackler;
  const Vec2 rel = opp - tackler;
  if (rel.squaredNorm() > to_ball.squaredNorm()) return false;  // beyond the ball
  const double len = to_ball.norm();
  if (len < 1e-9) return false;
  const Vec2 u = to_ball / len;
  const double along = rel.dot(u);
  const double side = std::fabs(rel.x() * u.y() - rel.y() * u.x());
  if (along < -margin || side > sizes + margin) return false;
  if (!opp_body) return true;
  return std::fabs(geom::angle_diff_deg(*opp_body, geom::dir_deg(to_ball))) <= 90.0;
}

bool deflect_pass(double fail, const Vec2& ball, double ball_speed, bool they_win_ball) {
  return they_win_ball && fail <= kDeflectMaxFail && ball_speed >= kDeflectMinSpeed && ball.x() < 0.0;
}

}  // namespace parallax::tactics
