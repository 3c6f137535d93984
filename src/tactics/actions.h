// The small body actions every behaviour uses, on the world model: go to a point, face a point,
// kick the ball away at a speed, a sustainable dash power. Each returns this cycle's command.
#pragma once

#include <optional>

#include "rcss/commands.h"
#include "world/world_model.h"

namespace parallax::tactics {

using geom::Vec2;

// Turn towards `target`, or dash there; nullopt when within `tol`.
std::optional<rcss::Command> go_to(const world::WorldModel& wm, const Vec2& target, double tol, double power);
// A body command that keeps facing `target` (a zero turn when already facing it, so the cycle
// still has its body command).
rcss::Command face(const world::WorldModel& wm, const Vec2& target);
// Kick so that the ball leaves at `speed` towards `target` (up to three kicks; this cycle's one).
// `max_kicks`: the kicks the plan may take (the closest it comes within them, when it cannot
// reach the velocity).
rcss::Command kick_to(const world::WorldModel& wm, const Vec2& target, double speed, int max_kicks = 3);
// A kick of several kicks under way: its target and speed, the kicks it was planned with and the
// cycle of its last kick. Its next kicks finish it within the kicks left instead of planning
// afresh: planned afresh every cycle with up to three kicks, a sequence kept finding a two-kick
// plan and never kicked its last (field players' kick-off passes; the goalie's goal kicks, moved
// round him 4 to 9 times).
struct KickSequence {
  Vec2 target = Vec2::Zero();
  double speed = 0.0;
  long last_cycle = -1000;
  int kicks_done = 0;
  int planned = 0;  // the kicks the plan took when chosen
  // This cycle's kick of the sequence (`now`: cycles sensed) when its last kick was the cycle
  // before and kicks are left; nullopt otherwise.
  std::optional<rcss::Command> next(const world::WorldModel& wm, long now);
};
// The first speed that brings a ball `dist` m away with `arrive` m/s left (capped at `max`).
double pass_speed(const world::WorldModel& wm, double dist, double arrive = 0.9, double max = 3.0);
double dash_power(const world::WorldModel& wm, double wanted, bool urgent, bool recovering = false);

}  // namespace parallax::tactics
