// The online coach's decisions from what it is sent: heterogeneous types for every field player
// before the first kick-off (type_choice.h), and in the second half the substitution of players
// whose stamina capacity will not last the match (stamina_watch.h), within the server's limits.
// Takes parsed messages and returns the commands to send; no I/O.
#pragma once

#include <string>
#include <vector>

#include "coach/stamina_watch.h"
#include "coach/type_choice.h"
#include "rcss/commands.h"
#include "rcss/messages.h"
#include "world/game_state.h"

namespace parallax::coach {

// A field player is substituted when his estimated capacity left is below this many stamina
// per cycle left in the match: about a full recovery (stamina_inc_max) every cycle, which is
// what our players spend. With 15, 10 matches against HELIOS base (k1) saw 3 substitutions in
// all; in one of them our field players used 48 a cycle in the second half, all ten ran out of
// capacity between cycles 5446 and 5840 and crawled from there, while HELIOS substituted three
// at 5600-5700 (it makes 2-3 a match, from cycle 5500).
// The estimated recovery is not used: on recorded matches it was the least reliable figure.
constexpr double kCapacityPerCycleLeft = 45.0;
// A substitute must be at least this fast (real_speed_max, m a cycle): the types left after the
// kick-off are the slow ones (the slowest near 0.75).
constexpr double kMinSubstituteSpeed = 0.85;
// Not in the last cycles of the match, when a fresh player would not play long enough to matter.
constexpr int kNoSubsInLastCycles = 100;

class CoachDecision {
 public:
  explicit CoachDecision(tactics::FormationSet formations) : formations_(std::move(formations)) {}

  // `game` has already taken `msg`. Returns what to send now.
  std::vector<rcss::Command> on_message(const rcss::Message& msg, const world::GameState& game);
  // What happened since the last call, for the log ("types ...", "substitute ...", warnings).
  std::vector<std::string> take_events() { return std::move(events_); }
  int changes_sent() const { return changes_sent_; }
  const StaminaWatch& watch() const { return stamina_; }
  int changes_refused() const { return changes_refused_; }

 private:
  TypeLimits limits(const world::GameState& game) const;
  std::vector<rcss::Command> send(const std::vector<TypeChange>& changes, const world::GameState& game,
                                  const char* why);

  tactics::FormationSet formations_;
  std::vector<rcss::PlayerType> types_;
  StaminaWatch stamina_;
  std::array<bool, 12> seen_{};
  std::array<bool, 12> substituted_{};
  bool initial_done_ = false;
  bool kicked_off_ = false;
  std::vector<int> used_;  // per type: uses since the first kick-off
  int subs_made_ = 0;
  rcss::PlayModeKind last_mode_ = rcss::PlayModeKind::kBeforeKickOff;
  int time_ = 0;  // the game time of the last see_global (the coach has no sense_body)
  int changes_sent_ = 0, changes_refused_ = 0;
  std::vector<std::string> events_;
};

}  // namespace parallax::coach
