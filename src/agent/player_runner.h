// Wires the player together for a live match: server session (network) -> parser -> player
// agent (world model, decision) -> commands -> network, with the decision clock choosing when.
#pragma once

#include <string>
#include <vector>

#include "agent/decision_clock.h"
#include "agent/server_session.h"
#include "rcss/commands.h"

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
  // Ask for v19's gaussian distance noise, (gaussian_see), once connected. The world model reads
  // sees the gaussian way from the server's (ok gaussian_see) on, so a recording replays alike.
  bool gaussian_see = false;
  DecisionClockConfig clock;
  bool verbose = false;
};

// What the player sends once the server answered its init or reconnect, before any see:
// (gaussian_see) with --gaussian-see, nothing otherwise.
std::vector<rcss::Command> after_connect_commands(const PlayerOptions& opts);

// Plays until the server goes away or a signal arrives; returns the process exit code.
int run_player(const PlayerOptions& opts);

}  // namespace parallax::agent
