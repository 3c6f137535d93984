// Value types for what one simulation step changes: a player's body and a ball. They hold exactly
// the quantities the server integrates, so the model, the log check and the skills share them.
#pragma once

#include "geom/vec2.h"

namespace parallax::physics {

using geom::Vec2;

struct BallState {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();  // after decay: the velocity the next step starts from (as in the rcg)
};

struct PlayerState {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();  // after decay, as sense_body and the rcg report it
  double body = 0.0;        // global degrees
  double neck = 0.0;        // relative to the body, degrees
  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;
};

// The server's _inc: the acceleration capped at accel_max is added, then the speed capped.
inline Vec2 accelerate(const Vec2& vel, const Vec2& accel, double accel_max, double speed_max) {
  if (accel.x() == 0.0 && accel.y() == 0.0) return vel;
  Vec2 a = accel;
  const double an = a.norm();
  if (an > accel_max) a *= accel_max / an;
  Vec2 v = vel + a;
  const double vn = v.norm();
  if (vn > speed_max) v *= speed_max / vn;
  return v;
}

}  // namespace parallax::physics
