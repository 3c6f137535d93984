// The coach's choice of heterogeneous player types. The rule (docs/coach.md):
//  * Every type is rated on what the roles need: top speed (real_speed_max), acceleration
//    (cycles from rest to 95 % of it at full power), stamina (what holding top speed costs beyond
//    the per-cycle recovery, stamina_inc_max) and ball control (kickable area). Each measure is
//    scaled to [0, 1] over the types on offer.
//  * Role weights (speed, acceleration, stamina, control): central defenders 0.7 0.2 0.1 0 (they
//    chase the through balls that beat us); forwards 0.6 0.15 0.1 0.15; wide defenders and
//    midfielders 0.55 0.15 0.3 0 (they run the flanks all match); central midfielders
//    0.5 0.15 0.35 0. Speed leads everywhere: the types' top speeds span 0.75-1.05 m a cycle,
//    and a slow type was a slow player all match whatever his stamina.
//  * Players choose in that order of roles (central defenders first), each the best type still
//    allowed; the goalie keeps the default type 0, whose catch area is the one the goalie's
//    skills plan with (a stretched catch area catches for sure only nearer: rcssserver
//    player.cpp, goalie catch).
//  * The server's limits (rcssserver coach.cpp OnlineCoach::change_player_type, team.cpp):
//    at most pt_max players of one type on the field (type 0 too unless
//    allow_mult_default_type); after the first kick-off at most subs_max substitutions, never
//    in play_on, and a type used since the kick-off is not given again.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "rcss/params.h"
#include "tactics/formation.h"

namespace parallax::coach {

struct TypeRating {
  int id = 0;
  double speed = 0.0;        // real_speed_max
  double accel_cycles = 0.0; // from rest to 95 % of top speed
  double drain = 0.0;        // stamina per cycle at top speed beyond the recovery
  double kickable = 0.0;     // kickable area
};
TypeRating rate_type(const rcss::ServerParams& sp, const rcss::PlayerType& type);

enum class RoleNeed { kCentralDefender, kForward, kWide, kCentralMidfielder, kGoalie };
// What the role of `unum` in the normal formation needs (wide: more than 10 m off the centre
// line with the ball on the centre spot).
RoleNeed role_need(const tactics::FormationSet& formations, int unum);
// The role's score of a type, given the ratings of all types on offer (for the scaling).
double type_score(RoleNeed need, const TypeRating& r, const std::vector<TypeRating>& all);

struct TypeChange {
  int unum = 0;
  int type = 0;
};

// What the server allows of one team at this moment: the types on the field now, and after
// the first kick-off how often each type has been used and how many substitutions are left.
struct TypeLimits {
  int pt_max = 1;
  bool allow_mult_default_type = false;
  std::array<int, 12> on_field{};  // type id of each unum (index 1..11), -1 unknown
  std::vector<int> used;           // per type id: uses since the first kick-off
  bool after_kick_off = false;
  int subs_left = 3;
  // True when giving `type` to `unum` is allowed now.
  bool allows(int unum, int type) const;
  void apply(const TypeChange& c);
};

// The assignment before the first kick-off: every field player gets the best allowed type for
// his role (the goalie type 0). Changes only for players whose type differs.
std::vector<TypeChange> initial_types(const rcss::ServerParams& sp, const std::vector<rcss::PlayerType>& types,
                                      const tactics::FormationSet& formations, int goalie_unum, TypeLimits limits);

// A substitution for a tired field player: the best allowed type for his role, or none.
std::optional<TypeChange> substitute(const rcss::ServerParams& sp, const std::vector<rcss::PlayerType>& types,
                                     const tactics::FormationSet& formations, int unum, const TypeLimits& limits);

}  // namespace parallax::coach
