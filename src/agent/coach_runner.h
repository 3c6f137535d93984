// The online coach: connects on the online-coach port, watches with (eye on) so it can answer
// (think) in synch mode, records what it receives, and otherwise stays quiet for now.
#pragma once

#include <string>

#include "agent/server_session.h"

namespace parallax::agent {

struct CoachOptions {
  SessionConfig session;
  std::string team = "Parallax";
  int version = 18;
  std::string record_dir;
};

int run_coach(const CoachOptions& opts);

}  // namespace parallax::agent
