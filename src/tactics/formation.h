// Where each player stands: for every situation (our attack, their attack, each kind of restart,
// before kick-off) a formation maps the ball's position to the 11 positions, by Delaunay
// triangulation of sample ball positions and linear interpolation inside each triangle (the
// method of HELIOS base's formations; files in its JSON layout, see formation_data.h).
// Outside the samples' hull the nearest point of the hull is used, so positions stay continuous.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "geom/delaunay.h"
#include "geom/vec2.h"
#include "rcss/play_mode.h"
#include "tactics/formation_data.h"

namespace parallax::tactics {

using Role = RoleType;

// One situation's formation: a file's samples and their triangulation.
class Formation {
 public:
  Formation() = default;
  // Checks what the data must hold to be played (11 roles, a triangulation when Delaunay);
  // nullopt with `error` otherwise.
  static std::optional<Formation> from_data(FormationData data, std::string& error);
  static std::optional<Formation> load(const std::string& path, std::string& error);

  const FormationData& data() const { return data_; }
  Role role(int unum) const { return data_.roles[index(unum)].type; }
  // The position of `unum` for a ball at `ball` (our frame), inside the pitch.
  geom::Vec2 position(int unum, const geom::Vec2& ball) const;

 private:
  static std::size_t index(int unum) { return unum < 1 || unum > 11 ? 0 : static_cast<std::size_t>(unum - 1); }
  FormationData data_;
  geom::Delaunay tri_;
};

// The situations that have a formation of their own, and their files' names.
enum class Shape {
  kBeforeKickOff,   // before-kick-off.conf (kick-offs, after goals)
  kNormal,          // normal.conf: play on, the ball contested
  kOffense,         // offense.conf: play on, we get the ball first by 2 cycles or more
  kDefense,         // defense.conf: play on, they get it first by 2 cycles or more
  kSetPlayOurs,     // setplay-our.conf: our free kicks (after their fouls and offsides too)
  kSetPlayTheirs,   // setplay-opp.conf: their free kicks, kick-ins and corners
  kKickInOurs,      // kickin-our.conf: our kick-ins and corners
  kGoalKickOurs,    // goal-kick-our.conf: our goal kick, our goalie holding the ball
  kGoalKickTheirs,  // goal-kick-opp.conf: their goal kick, their goalie holding the ball
  kCount
};
const char* file_name(Shape s);

// The formation for a play mode (seen from `our_side`), the ball, and who wins the ball in play
// (cycles to the ball for us and them; -1 when nobody reaches it).
Shape shape_for(const rcss::PlayMode& mode, rcss::Side our_side, const geom::Vec2& ball, int our_cycles,
                int their_cycles);

class FormationSet {
 public:
  // Parallax's own formations (formation_rule.cpp), the same the shipped files hold unless
  // they have been edited; used when no directory is given.
  static FormationSet builtin();
  // Reads every situation's file from `dir`; nullopt with `error` naming the file and what is
  // wrong. The roles (and the goalie's number) are the normal formation's and must agree with
  // every other Delaunay file's.
  static std::optional<FormationSet> load_dir(const std::string& dir, std::string& error);
  // load_dir, or the built-in formations when `dir` is empty (the player's and the coach's
  // --formation option).
  static std::optional<FormationSet> load_or_builtin(const std::string& dir, std::string& error);

  const Formation& get(Shape s) const { return shapes_[static_cast<std::size_t>(s)]; }
  // The player's role, from the normal formation.
  Role role(int unum) const { return get(Shape::kNormal).role(unum); }
  int goalie_unum() const;
  // Kick-off position: in our half and, unless it is our kick-off, outside the centre circle.
  geom::Vec2 kickoff_position(int unum, bool our_kickoff) const;

 private:
  static std::optional<FormationSet> assemble(std::array<Formation, static_cast<std::size_t>(Shape::kCount)> shapes,
                                              std::string& error);
  std::array<Formation, static_cast<std::size_t>(Shape::kCount)> shapes_;
};

// Parallax's formation data for one situation (formation_rule.cpp).
FormationData builtin_formation_data(Shape s);

}  // namespace parallax::tactics
