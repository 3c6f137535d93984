// Where to turn the head while the ball is at our feet (or about to be): the ball within the
// server's visible_distance is seen whatever the head does, so the view cone is free to refresh
// the players the on-ball search plans against. The head goes where the stalest players are,
// counting those ahead (where passes go) more.
#pragma once

#include <vector>

#include "geom/vec2.h"

namespace parallax::tactics {

using geom::Vec2;

struct Seen {
  Vec2 pos = Vec2::Zero();
  int age = 0;  // cycles since seen
};

// The neck angle (relative to `body_next`, within [-max_neck, max_neck]) whose view cone of
// half width `half_view` covers the most staleness: the sum over players within 40 m of
// min(age, 20), weighted up to 1.5 for those towards their goal.
double scan_neck_angle(const Vec2& self, double body_next, const std::vector<Seen>& players,
                       double half_view, double max_neck = 90.0);

}  // namespace parallax::tactics
