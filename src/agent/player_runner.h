// Wires the player together for a live match: server session (network) -> parser -> player
// agent (world model, decision) -> commands -> network, with the decision clock choosing when.
#pragma once

#include <string>

#include "agent/decision_clock.h"
#include "agent/server_session.h"

namespace parallax::agent {

struct PlayerOptions {
  SessionConfig session;
  std::string team = "Parallax";
  bool goalie = false;
  int version = 18;
  int reconnect_unum = 0;  // > 0: (reconnect TEAM N) instead of (init ...)
  std::string formation_dir;  // empty: the built-in formations
  std::string record_dir;      // empty: no recording
  std::string estimator = "denoiser";
  bool say = true;  // talk to teammates and listen to them (comm/)
  DecisionClockConfig clock;
  bool verbose = false;
};

// Plays until the server goes away or a signal arrives; returns the process exit code.
int run_player(const PlayerOptions& opts);

}  // namespace parallax::agent
