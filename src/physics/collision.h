// Overlap resolution after all objects moved (Stadium::collisions): overlapping bodies are pushed
// apart to touching distance and their velocities are reversed and damped by 0.1.
#pragma once

#include <vector>

#include "physics/state.h"

namespace parallax::physics {

// One round body for the resolver; `vel` is the post-step (already decayed) velocity.
struct Body {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double radius = 0.0;
  bool is_ball = false;
  bool collided = false;  // output
};

// Resolves overlaps in place, up to 10 rounds as the server does. In play_on a ball-player
// overlap moves both; otherwise only the player moves. Returns true when any collision happened.
bool resolve_collisions(std::vector<Body>& bodies, bool play_on);

// The velocity an object keeps after a collision (vel * -0.1).
inline Vec2 collided_velocity(const Vec2& vel) { return vel * -0.1; }

}  // namespace parallax::physics
