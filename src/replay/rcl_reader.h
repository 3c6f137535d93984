// Reads an rcssserver text log (.rcl): every command datagram each player and coach sent, stamped
// with the time and stoppage count at which the server received it, plus referee lines.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rcss/sexp.h"

namespace parallax::replay {

struct RclEntry {
  enum class Source { kPlayer, kCoach, kReferee };
  int time = 0;
  int stoppage = 0;
  Source source = Source::kPlayer;
  std::string team;  // empty for the trainer and the referee
  int unum = 0;      // players only
  std::string text;  // the raw datagram (or the referee message)
  // The datagram's commands, e.g. (dash 100 0) and (turn_neck 30); empty if it did not parse.
  std::vector<rcss::SExp> commands;
};

// Parses one line `T,S<TAB>Recv TEAM_UNUM: (...)...` / `T,S<TAB>(referee ...)`; nullopt otherwise.
std::optional<RclEntry> parse_rcl_line(std::string_view line);

// Splits a command datagram into its top-level commands (quoted strings respected). Parsing stops
// at the first malformed command, as the server's parser does.
std::vector<rcss::SExp> split_commands(std::string_view datagram);

// Reads a whole file in order. nullopt (with `error` set) when it cannot be opened.
std::optional<std::vector<RclEntry>> read_rcl(const std::string& path, std::string* error = nullptr);

// The number argument `i` (after the name) of a command, if it is one.
std::optional<double> command_number(const rcss::SExp& cmd, std::size_t i);

}  // namespace parallax::replay
