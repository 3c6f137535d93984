// Command-line and config-file options of the player and coach (Boost.Program_options). Every
// option can also be set in a conf/ file; the command line wins.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agent/coach_runner.h"
#include "agent/player_runner.h"

namespace parallax::agent {

struct ParsedOptions {
  std::optional<PlayerOptions> player;
  std::optional<CoachOptions> coach;
  std::string help;   // set when --help was asked for
  std::string error;  // set when the options are wrong
};

ParsedOptions parse_player_options(const std::vector<std::string>& args);
ParsedOptions parse_coach_options(const std::vector<std::string>& args);

}  // namespace parallax::agent
