// The on-ball decision on the world model: the race field built from what we know (every
// opponent planned against his uncertainty region, the goalie with his catch reach in his area,
// teammates beyond the offside line kept out of forward balls), the chain search run, and its
// first action turned into this cycle's kick.
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "rcss/commands.h"
#include "tactics/chain_search.h"
#include "tactics/situation.h"
#include "world/world_model.h"

namespace parallax::tactics {

// One type's run profile per player type id, built once from the world model's types.
class RunProfiles {
 public:
  const RunProfile& of(const world::WorldModel& wm, const rcss::PlayerType& type);

 private:
  // A deque: adding a type keeps the references handed out before valid.
  std::deque<std::pair<const rcss::PlayerType*, RunProfile>> cache_;
};

struct OnBallChoice {
  ChainResult search;
  rcss::Command command;
  int kicks = 0;        // kicks the kick skill plans for it (0: a hold)
  int receiver_unum = 0;  // the teammate the search expects to get the ball (0: none or us)
  std::string summary;  // for the event log
};

// A teammate's body for the race: seen within 2 cycles, else the way he runs when he runs at
// 0.4 m a cycle or more (players dash forwards), else unknown. Without it the race gave a
// teammate running away at full speed one turn, when at his speed a turn gets only 30 degrees
// round: a leading pass in front of our no. 10, running back towards the passer, was judged his
// at 0.96 and was lost.
std::optional<double> mate_race_body(const world::PlayerState& p);

// The race field as the world model sees it (self first); `profiles` must outlive it. Who is
// offside is worked out per holder by generate_actions.
RaceField race_field(const world::WorldModel& wm, RunProfiles& profiles);

// The decision with the ball kickable. `set_play`: a restart's taker (no dribble, no hold).
std::optional<OnBallChoice> decide_on_ball(const world::WorldModel& wm, const Situation& s, RunProfiles& profiles,
                                           bool set_play, const ChainOptions& opt = {}, int held_cycles = 0);

}  // namespace parallax::tactics
