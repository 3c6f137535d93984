// How a player gets to a point: the per-cycle choice between turning and dashing (forward with a
// small direction correction, or omni-directional without turning), simulated with the step model
// so that a predicted cycle count is exactly what executing the plan takes in the model.
#pragma once

#include "physics/player_model.h"

namespace parallax::physics {

// Two ways of moving; plan_reach tries both and keeps the faster.
enum class ReachMode {
  kTurnThenDash,  // turn until facing the target (within what the tolerance allows), then dash
  kOmniDash,      // never turn: dash straight at the target in any direction (v18+ dash dir)
  kAuto,          // per cycle: omni-dash when the target is close or nearly ahead/behind, else turn
};

struct ReachOptions {
  double tolerance = 0.5;     // done when this close to the target
  double max_power = 100.0;   // dash power ceiling (stamina policy chooses it)
  int max_cycles = 60;
  // plan_reach: cycles a plan that dashes now may lose to one that turns first and still be
  // chosen. A turn pays only if the target stays put; targets that move every cycle (a defence's)
  // had players turning again each cycle (five times HELIOS's turns of 5-60 degrees while running).
  int turn_slack = 0;
  double turn_slack_max_dir = 30.0;  // ... and whose dash is at most this far off the body's line
};

// This cycle's command under a mode. Dashes are powered to land on the target, not past it.
PlayerCommand reach_command(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                            const Vec2& target, ReachMode mode, const ReachOptions& opt);

struct ReachPlan {
  int cycles = -1;  // -1: not within max_cycles
  int turns = 0;
  int dashes = 0;
  ReachMode mode = ReachMode::kTurnThenDash;
  PlayerCommand first;  // what to do this cycle (kNone when already there)
};

// Cycles for one mode: first cycle after which the player is within the tolerance.
ReachPlan simulate_reach(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                         const Vec2& target, ReachMode mode, const ReachOptions& opt);
// The fastest of the modes (in enum order on ties), except that with opt.turn_slack > 0 a plan
// whose first command is a dash within turn_slack_max_dir of the body's line is preferred to a
// faster one that turns first when it takes at most turn_slack cycles more. Re-planning every
// cycle may switch modes, so its `cycles` can exceed what replanned execution takes;
// replanned_reach_cycles() is exact.
ReachPlan plan_reach(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                     const Vec2& target, const ReachOptions& opt);

// Cycles taken when plan_reach is re-run every cycle and its first command executed (exactly
// what go_to_point does); -1 beyond max_cycles.
int replanned_reach_cycles(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                           const Vec2& target, const ReachOptions& opt);

// Whether following `mode` for exactly `n` cycles ends within the tolerance of `target`
// (arriving earlier and then holding the spot counts). Reports turns and dashes used.
bool reach_in_exactly(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                      const Vec2& target, ReachMode mode, const ReachOptions& opt, int n,
                      ReachPlan* plan = nullptr);

// Where the player drifts to in n cycles without commands.
Vec2 drift_pos(const PlayerType& type, const PlayerState& s, int n);

}  // namespace parallax::physics
