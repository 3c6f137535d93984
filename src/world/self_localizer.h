// A first self localisation from one see: head direction from a line, position as the mean of
// the flags' implied positions. The world-model issue replaces this with region intersection.
#pragma once

#include <optional>

#include "geom/vec2.h"
#include "rcss/messages.h"

namespace parallax::world {

struct SelfFix {
  geom::Vec2 pos;
  double head = 0;  // global head direction
};

// `flip` is true for the right side (landmarks negated into our frame). `head_guess` is used
// when no line is visible.
std::optional<SelfFix> localize_from_see(const rcss::SeeMsg& see, bool flip,
                                         std::optional<double> head_guess);

// Head direction implied by a line sighting when standing at `pos` (our frame).
std::optional<double> head_from_line(const rcss::SeenLine& line, const geom::Vec2& pos, bool flip);

}  // namespace parallax::world
