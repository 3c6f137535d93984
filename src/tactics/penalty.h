// The penalty shoot-out (rcssserver referee.cpp PenaltyRef): kicks at one goal, the one nearer
// the ball, whichever side of our frame it is. The kicking team's field players other than the
// taker stand in the centre circle, its goalie near a goal line outside the penalty area's width
// (|x| >= 51, |y| >= 18.66); the defending team's field players in the circle, its goalie within
// pen_max_goalie_dist_x of the goal line between the posts until the kick. The taker may kick
// several times (pen_allow_mult_kicks) within pen_taken_wait cycles; a catch inside the area by
// the defending goalie is a miss.
#pragma once

#include <optional>

#include "rcss/commands.h"
#include "world/world_model.h"

namespace parallax::tactics {

// Who takes our n-th kick (n from 1): forwards first, the goalie last, then round again (the
// server lets nobody kick twice before all eleven have).
int penalty_taker(int n);

// The x of the shoot-out goal in our frame: the goal nearer the ball.
double penalty_goal_x(const world::WorldModel& wm);

// Where a field player waits in the centre circle (radius 5 m, spread by number).
geom::Vec2 penalty_circle_spot(int unum);

// This cycle's body command in the shoot-out. `our_kick`: our team takes this kick;
// `taker`: the unum of our taker (ours only).
std::optional<rcss::Command> penalty_play(const world::WorldModel& wm, bool our_kick, int taker);

}  // namespace parallax::tactics
