// Play modes as rcssserver names them, seen from our side: "ours"/"theirs" instead of l/r.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace parallax::rcss {

enum class Side { kLeft, kRight };

inline char side_char(Side s) { return s == Side::kLeft ? 'l' : 'r'; }
inline Side opposite(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
std::optional<Side> parse_side(std::string_view s);

// The server's play modes without the side suffix; the side is kept apart in PlayMode.
enum class PlayModeKind {
  kUnknown,
  kBeforeKickOff,
  kTimeOver,
  kPlayOn,
  kKickOff,
  kKickIn,
  kFreeKick,
  kCornerKick,
  kGoalKick,
  kGoal,
  kDropBall,
  kOffside,
  kPenaltyKick,
  kFirstHalfOver,
  kPause,
  kHumanJudge,
  kFoulCharge,
  kFoulPush,
  kFoulMultipleAttack,
  kFoulBallOut,
  kBackPass,
  kFreeKickFault,
  kCatchFault,
  kIndirectFreeKick,
  kPenaltySetup,
  kPenaltyReady,
  kPenaltyTaken,
  kPenaltyMiss,
  kPenaltyScore,
  kIllegalDefense,
  kGoalieCatchBall,  // the pmode fullstate shows while a goalie holds the ball
};

struct PlayMode {
  PlayModeKind kind = PlayModeKind::kUnknown;
  std::optional<Side> side;  // the side named by the suffix, if any

  bool operator==(const PlayMode& o) const { return kind == o.kind && side == o.side; }
  bool operator!=(const PlayMode& o) const { return !(*this == o); }

  // For restarts (kick_off, kick_in, free_kick, corner, goal_kick, indirect): the side with the ball.
  // For faults (offside, foul_charge, back_pass, ...): the side that committed it, so the ball is
  // the other side's. This returns the side whose restart it is, whatever the naming rule.
  std::optional<Side> ball_owner() const;
  // True when this is a restart in which the ball is `side`'s (set play to take).
  bool is_set_play_for(Side side) const;
  // Moves are allowed (before_kick_off and after goals).
  bool allows_move() const;
  // Time does not advance in these modes.
  bool is_stoppage() const;
};

// Parses a play-mode name as found in init, hear referee and fullstate (e.g. "kick_off_l",
// "goal_r_3" is not a mode: use parse_referee for referee words).
std::optional<PlayMode> parse_play_mode(std::string_view name);
std::string to_string(const PlayMode& m);

}  // namespace parallax::rcss
