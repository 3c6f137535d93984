// Reads an rcssserver game log (.rcg version 5/6 text, gzip or not) into plain values: the
// parameters, player types, play-mode changes and every show line's true ball and player states.
// Used as ground truth by the physics check and the world-model replay benchmark.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/vec2.h"
#include "rcss/params.h"
#include "rcss/play_mode.h"

namespace parallax::replay {

using geom::Vec2;

// Player state bits of the monitor protocol (rcssserver types.h).
namespace state_bit {
constexpr unsigned kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8, kCatch = 0x10,
                   kCatchFault = 0x20, kBallCollide = 0x400, kPlayerCollide = 0x800,
                   kTackle = 0x1000, kTackleFault = 0x2000, kBackPass = 0x4000,
                   kFreeKickFault = 0x8000, kPostCollide = 0x10000, kFoulCharged = 0x20000,
                   kYellow = 0x40000, kRed = 0x80000, kIllegalDefense = 0x100000;
}

// Order of the (c ...) counters in a v6 show.
enum Counter {
  kCountKick, kCountDash, kCountTurn, kCountCatch, kCountMove, kCountTurnNeck, kCountChangeView,
  kCountSay, kCountTackle, kCountPointTo, kCountAttentionTo, kCountChangeFocus, kCounterSlots
};

struct RcgBall {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
};

struct RcgPlayer {
  char side = 'l';
  int unum = 0;
  int type = 0;
  unsigned state = 0;  // 0 = not connected
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double body = 0.0;  // global degrees
  double neck = 0.0;  // relative to the body
  bool pointing = false;
  Vec2 point = Vec2::Zero();
  bool view_high = true;
  double view_width = 90.0;  // degrees
  double focus_dist = 0.0, focus_dir = 0.0;
  double stamina = 0.0, effort = 0.0, recovery = 0.0, capacity = 0.0;
  char focus_side = 0;  // attentionto target, 0 when none
  int focus_unum = 0;
  std::array<int, kCounterSlots> counters{};

  bool enabled() const { return state != 0; }
  bool has(unsigned bit) const { return (state & bit) != 0; }
};

struct RcgShow {
  int time = 0;
  int stoppage_index = 0;  // 0 for the first show of a time, then 1, 2 ... during stoppages
  rcss::PlayMode playmode;
  RcgBall ball;
  std::array<RcgPlayer, 22> players;  // left 1..11 at 0..10, right 1..11 at 11..21

  static int index(char side, int unum) { return (side == 'l' ? 0 : 11) + unum - 1; }
};

struct RcgPlayModeChange {
  int time = 0;
  rcss::PlayMode mode;
};

struct RcgScore {
  int time = 0;
  int left = 0, right = 0;
};

// A line of the file that could not be read as what it claims to be.
struct RcgProblem {
  long line = 0;  // 1-based line number
  std::string what;
};

struct RcgLog {
  int version = 0;
  rcss::ServerParams server;
  rcss::PlayerParams player;
  std::vector<rcss::PlayerType> types;
  std::vector<RcgPlayModeChange> playmodes;
  std::vector<RcgShow> shows;
  std::string team_left, team_right;
  std::vector<RcgScore> scores;  // every (team ...) line, in order
  // Malformed or truncated lines (skipped); empty for a clean log. Tools that must not report a
  // silently wrong figure refuse a log with problems.
  std::vector<RcgProblem> problems;

  // The type of a player in a show, falling back to the default when the id is unknown.
  const rcss::PlayerType& type_of(const RcgPlayer& p) const;
};

// Parses one `(show ...)` line; false when it is not a well-formed show.
bool parse_show_line(std::string_view line, RcgShow& out);

// Reads a whole file. nullopt (with `error` set) when it cannot be opened or is not an rcg.
std::optional<RcgLog> read_rcg(const std::string& path, std::string* error = nullptr);

}  // namespace parallax::replay
