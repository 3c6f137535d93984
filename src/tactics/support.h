// Where a player without the ball stands while a teammate has it: ahead of his formation spot
// (forwards most, defenders least) so that a forward pass has someone to reach, then moved
// within a few metres to where the pass lane from the ball is clear of opponents and nobody
// stands next to him, never beyond the offside line.
#pragma once

#include <vector>

#include "geom/vec2.h"
#include "tactics/formation.h"

namespace parallax::tactics {

using geom::Vec2;

// How far ahead of the formation spot a role stands while we have the ball (m).
double support_push(Role role);

// The spot; `opponents` are their positions as we know them.
Vec2 support_position(const Vec2& formation_spot, Role role, const Vec2& ball, double offside_x,
                      const std::vector<Vec2>& opponents);

// Score of one spot (higher is better): progress, a clear lane from the ball, room around it,
// and staying near the pushed formation spot.
double support_score(const Vec2& spot, const Vec2& anchor, const Vec2& ball, const std::vector<Vec2>& opponents);

}  // namespace parallax::tactics
