// Where each player stands: a kick-off position and a home position that follows the ball,
// read from a plain text file in formations/ so positions change without rebuilding.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "geom/vec2.h"

namespace parallax::tactics {

enum class Role { kGoalie, kDefender, kMidfielder, kForward };

struct FormationSlot {
  Role role = Role::kMidfielder;
  geom::Vec2 kickoff{0, 0};
  geom::Vec2 home{0, 0};
  geom::Vec2 follow{0.5, 0.5};
  double min_x = -52.5, max_x = 52.5;
};

class Formation {
 public:
  // A built-in 4-3-3, used when no file is given.
  static Formation default_formation();
  // Parses a formation file; nullopt (and `error` set) when it is malformed or incomplete.
  static std::optional<Formation> parse(const std::string& text, std::string& error);
  static std::optional<Formation> load(const std::string& path, std::string& error);

  const FormationSlot& slot(int unum) const { return slots_.at(clamp_unum(unum)); }
  // Home position of `unum` for a ball at `ball` (our frame), inside the pitch.
  geom::Vec2 position(int unum, const geom::Vec2& ball) const;
  // Kick-off position: in our half and, unless it is our kick-off, outside the centre circle.
  geom::Vec2 kickoff_position(int unum, bool our_kickoff) const;

 private:
  static std::size_t clamp_unum(int unum) { return unum < 1 || unum > 11 ? 1 : unum; }
  std::array<FormationSlot, 12> slots_{};
};

}  // namespace parallax::tactics
