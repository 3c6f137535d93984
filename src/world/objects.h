// What the world model knows about each object, in our own frame: our goal at x = -52.5,
// whichever side we play on (the right side's sightings are flipped on the way in).
#pragma once

#include <optional>
#include <vector>

#include "geom/vec2.h"

namespace parallax::world {

using geom::Vec2;

struct SelfState {
  Vec2 pos{0, 0};
  Vec2 vel{0, 0};
  double body = 0;  // global body direction, degrees
  double neck = 0;  // relative to the body
  double head() const { return geom::normalize_deg(body + neck); }
  double stamina = 8000, effort = 1, capacity = 130600;
  bool localized = false;  // at least one see gave a position
  int pos_age = 1000;      // cycles since the position was last fixed from a see
};

struct BallState {
  Vec2 pos{0, 0};
  Vec2 vel{0, 0};
  int age = 1000;       // cycles since seen; 0 = seen this cycle
  int vel_age = 1000;   // cycles since the velocity was measured
  double seen_dist = 0; // distance at the last sighting
  Vec2 seen_pos{0, 0};  // where it was last seen
  bool known() const { return age < 1000; }
};

struct PlayerState {
  bool teammate = false;
  int unum = 0;  // 0 when the number was never seen
  bool goalie = false;
  Vec2 pos{0, 0};
  Vec2 vel{0, 0};
  std::optional<double> body;  // global, when seen with a number
  int age = 0;                 // cycles since seen
  bool kicking = false, tackling = false;
};

}  // namespace parallax::world
