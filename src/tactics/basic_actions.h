// The first team's actions, each turning an intention into this cycle's body command:
// go to a point, face a point, kick the ball towards a point. The skills issue supersedes these
// with physics-exact versions; they are kept small and readable on purpose.
#pragma once

#include <optional>

#include "rcss/commands.h"
#include "world/world_model.h"

namespace parallax::tactics {

using geom::Vec2;

// Turn towards `target` when it is off by more than `angle_tolerance`, else dash at `power`.
// Returns nullopt when already within `arrive_dist` of the target.
std::optional<rcss::Command> go_to(const world::WorldModel& wm, const Vec2& target,
                                   double arrive_dist, double power,
                                   double angle_tolerance = 12.0);

// Turn so the body faces `target`.
rcss::Command face(const world::WorldModel& wm, const Vec2& target);

// Kick the kickable ball so it leaves at about `speed` m/cycle towards `target`.
rcss::Command kick_to(const world::WorldModel& wm, const Vec2& target, double speed);

// Where and when we can first reach the ball's path (simple model: straight run at top speed
// after a turn). Returns the ball position at that cycle.
struct Intercept {
  int cycles = 0;
  Vec2 point{0, 0};
};
Intercept estimate_intercept(const world::WorldModel& wm, const Vec2& player_pos,
                             double speed_max, int max_cycles = 50);

// Dash power that keeps stamina for the rest of the half.
double stamina_aware_power(const world::WorldModel& wm, double wanted);

}  // namespace parallax::tactics
