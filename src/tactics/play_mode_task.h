// Which behaviour each play mode calls for, from our side: the one table the decision
// dispatches on (tested for every mode string the server sends).
#pragma once

#include "rcss/play_mode.h"

namespace parallax::tactics {

enum class ModeTask {
  kIdle,            // time_over: the match is over
  kKickOffPlaces,   // before_kick_off, goal_*, first_half_over: move to the kick-off places
  kPlay,            // play_on, drop_ball (and a referee's pause or human judge: keep playing)
  kOurRestart,      // kick_off, kick_in, free_kick, corner_kick, goal_kick, indirect_free_kick,
                    // penalty_kick, goalie_catch_ball ours, and their faults (offside, fouls,
                    // back_pass, free_kick_fault, catch_fault, illegal_defense)
  kTheirRestart,    // the same, theirs
  kPenaltyOurs,     // shoot-out, our kick: penalty_setup/ready/taken ours
  kPenaltyTheirs,   // shoot-out, their kick
  kPenaltyBetween,  // penalty_miss/score of either side: back to the shoot-out places
};

ModeTask mode_task(const rcss::PlayMode& mode, rcss::Side ours);
const char* to_string(ModeTask t);

}  // namespace parallax::tactics
