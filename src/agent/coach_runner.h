// The online coach: connects on the online-coach port, watches with (eye on) so it can answer
// (think) in synch mode, records what it receives, and sends what coach::CoachDecision decides
// (heterogeneous types before kick-off, substitutions of tired players).
#pragma once

#include <string>

#include "agent/server_session.h"

namespace parallax::agent {

struct CoachOptions {
  SessionConfig session;
  std::string team = "Parallax";
  int version = 18;
  std::string record_dir;
  std::string formation_dir;  // roles for the type choice; empty: the built-in formations
};

int run_coach(const CoachOptions& opts);

}  // namespace parallax::agent
