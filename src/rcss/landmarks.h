// The 55 fixed landmarks (53 flags, 2 goals) in the server's global frame (rcssserver's
// landmarkreader defaults). Names are as they appear in see messages, e.g. "f c t", "g r".
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "geom/vec2.h"

namespace parallax::rcss {

struct Landmark {
  std::string name;
  geom::Vec2 pos;  // server-global frame
};

// Index of a landmark by name; nullopt when the name is not a landmark.
std::optional<int> landmark_index(std::string_view name);
const Landmark& landmark(int index);
int landmark_count();

}  // namespace parallax::rcss
