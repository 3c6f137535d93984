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
  double recovery = 1;      // not printed: tracked by the server's rule (5.4)
  bool localized = false;  // at least one see gave a position
  int pos_age = 1000;      // cycles since the position was last fixed from a see
  double pos_sigma = 10;   // 1-sigma position error per axis, as the localiser believes
  double head_half = 180;  // half width of the head direction interval, degrees
  // v18 change_focus state: distance and direction relative to the neck.
  double focus_dist = 0, focus_dir = 0;
  Vec2 focus_point() const { return pos + geom::polar(focus_dist, head() + focus_dir); }
  bool collided = false;   // the last step had a collision
};

struct BallState {
  Vec2 pos{0, 0};
  Vec2 vel{0, 0};
  int age = 1000;       // cycles since seen; 0 = seen this cycle
  int vel_age = 1000;   // cycles since the velocity was measured
  double seen_dist = 0; // distance at the last sighting
  Vec2 seen_pos{0, 0};  // where it was last seen
  double pos_sigma = 1; // 1-sigma position error per axis
  int heard_age = 1000; // cycles since a teammate told us where it is
  bool known() const { return age < 1000; }
  // Cycles since we last learned where it is, by seeing it or by hearing it.
  int info_age() const { return age < heard_age ? age : heard_age; }
};

struct PlayerState {
  bool teammate = false;
  int unum = 0;  // 0 when the number was never seen
  bool goalie = false;
  Vec2 pos{0, 0};
  Vec2 vel{0, 0};
  std::optional<double> body;  // global, when seen with a number
  int age = 0;                 // cycles since seen, or told of by a teammate
  int body_age = 1000;         // cycles since the body direction was seen
  double pos_sigma = 1;        // 1-sigma position error per axis
  bool kicking = false, tackling = false;
};

}  // namespace parallax::world
