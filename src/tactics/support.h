// Where a player without the ball stands while a teammate has it: ahead of his formation spot
// (forwards most, defenders least) so that a forward pass has someone to reach, then moved
// within a few metres to where the pass lane from the ball is clear of opponents and nobody
// (of theirs or of ours) stands next to him, never beyond the offside line. Last cycle's spot
// is kept unless another is clearly better: the best of a few candidates had jumped by metres
// from one cycle to the next, and a forward turned to each new spot and back to face the ball
// (in one match 17 cycles for 1.2 m).
#pragma once

#include <optional>
#include <vector>

#include "geom/vec2.h"
#include "tactics/formation.h"

namespace parallax::tactics {

using geom::Vec2;

// How far ahead of the formation spot a role stands while we have the ball (m).
double support_push(Role role);

// What a spot is scored against.
struct SupportScene {
  Vec2 ball = Vec2::Zero();
  std::vector<Vec2> opponents;  // their positions as we know them
  std::vector<Vec2> teammates;  // ours, the player himself left out
  double room = 5.0;            // an opponent nearer than this marks the spot (support_position
                                // sets it from the role)
};

// The spot; `previous` is last cycle's, kept unless another scores kKeepBonus better.
Vec2 support_position(const Vec2& formation_spot, Role role, double offside_x, const SupportScene& scene,
                      const std::optional<Vec2>& previous = std::nullopt);

// The room a role wants from opponents: a forward on their line always has defenders near him.
double support_room(Role role);

// Score of one spot (higher is better): progress, a clear lane from the ball, room around it
// from opponents and teammates, and staying near the pushed formation spot.
double support_score(const Vec2& spot, const Vec2& anchor, const SupportScene& scene);

}  // namespace parallax::tactics
