#include "rcss/play_mode.h"

#include <array>
#include <utility>

namespace parallax::rcss {

namespace {

struct ModeName {
  const char* base;
  PlayModeKind kind;
  bool sided;
  bool fault;  // suffix names the offender, not the team with the ball
};

constexpr std::array<ModeName, 30> kModes = {{
    {"before_kick_off", PlayModeKind::kBeforeKickOff, false, false},
    {"time_over", PlayModeKind::kTimeOver, false, false},
    {"play_on", PlayModeKind::kPlayOn, false, false},
    {"kick_off", PlayModeKind::kKickOff, true, false},
    {"kick_in", PlayModeKind::kKickIn, true, false},
    {"free_kick", PlayModeKind::kFreeKick, true, false},
    {"corner_kick", PlayModeKind::kCornerKick, true, false},
    {"goal_kick", PlayModeKind::kGoalKick, true, false},
    {"goal", PlayModeKind::kGoal, true, false},
    {"drop_ball", PlayModeKind::kDropBall, false, false},
    {"offside", PlayModeKind::kOffside, true, true},
    {"penalty_kick", PlayModeKind::kPenaltyKick, true, false},
    {"first_half_over", PlayModeKind::kFirstHalfOver, false, false},
    {"pause", PlayModeKind::kPause, false, false},
    {"human_judge", PlayModeKind::kHumanJudge, false, false},
    {"foul_charge", PlayModeKind::kFoulCharge, true, true},
    {"foul_push", PlayModeKind::kFoulPush, true, true},
    {"foul_multiple_attack", PlayModeKind::kFoulMultipleAttack, true, true},
    {"foul_ballout", PlayModeKind::kFoulBallOut, true, true},
    {"back_pass", PlayModeKind::kBackPass, true, true},
    {"free_kick_fault", PlayModeKind::kFreeKickFault, true, true},
    {"catch_fault", PlayModeKind::kCatchFault, true, true},
    {"indirect_free_kick", PlayModeKind::kIndirectFreeKick, true, false},
    {"penalty_setup", PlayModeKind::kPenaltySetup, true, false},
    {"penalty_ready", PlayModeKind::kPenaltyReady, true, false},
    {"penalty_taken", PlayModeKind::kPenaltyTaken, true, false},
    {"penalty_miss", PlayModeKind::kPenaltyMiss, true, false},
    {"penalty_score", PlayModeKind::kPenaltyScore, true, false},
    {"illegal_defense", PlayModeKind::kIllegalDefense, true, true},
    {"goalie_catch_ball", PlayModeKind::kGoalieCatchBall, true, false},
}};

const ModeName* find_kind(PlayModeKind k) {
  for (const auto& m : kModes)
    if (m.kind == k) return &m;
  return nullptr;
}

}  // namespace

std::optional<Side> parse_side(std::string_view s) {
  if (s == "l") return Side::kLeft;
  if (s == "r") return Side::kRight;
  return std::nullopt;
}

std::optional<Side> PlayMode::ball_owner() const {
  const ModeName* m = find_kind(kind);
  if (!m || !m->sided || !side) return std::nullopt;
  return m->fault ? opposite(*side) : *side;
}

bool PlayMode::is_set_play_for(Side s) const {
  switch (kind) {
    case PlayModeKind::kKickOff:
    case PlayModeKind::kKickIn:
    case PlayModeKind::kFreeKick:
    case PlayModeKind::kCornerKick:
    case PlayModeKind::kGoalKick:
    case PlayModeKind::kIndirectFreeKick:
    case PlayModeKind::kGoalieCatchBall:
    case PlayModeKind::kOffside:
    case PlayModeKind::kFoulCharge:
    case PlayModeKind::kFoulPush:
    case PlayModeKind::kFoulMultipleAttack:
    case PlayModeKind::kFoulBallOut:
    case PlayModeKind::kPenaltyKick:
    case PlayModeKind::kBackPass:
    case PlayModeKind::kFreeKickFault:
    case PlayModeKind::kCatchFault:
    case PlayModeKind::kIllegalDefense:
      return ball_owner() == s;
    default:
      return false;
  }
}

bool PlayMode::allows_move() const {
  return kind == PlayModeKind::kBeforeKickOff || kind == PlayModeKind::kGoal;
}

bool PlayMode::is_stoppage() const {
  switch (kind) {
    case PlayModeKind::kBeforeKickOff:
    case PlayModeKind::kTimeOver:
    case PlayModeKind::kGoal:
    case PlayModeKind::kOffside:
    case PlayModeKind::kFoulCharge:
    case PlayModeKind::kBackPass:
    case PlayModeKind::kFreeKickFault:
    case PlayModeKind::kCatchFault:
    case PlayModeKind::kIllegalDefense:
      return true;
    default:
      return false;
  }
}

std::optional<PlayMode> parse_play_mode(std::string_view name) {
  for (const auto& m : kModes) {
    const std::string_view base(m.base);
    if (!m.sided) {
      if (name == base) return PlayMode{m.kind, std::nullopt};
      continue;
    }
    if (name.size() == base.size() + 2 && name.substr(0, base.size()) == base &&
        name[base.size()] == '_') {
      if (auto s = parse_side(name.substr(base.size() + 1))) return PlayMode{m.kind, s};
    }
  }
  return std::nullopt;
}

std::string to_string(const PlayMode& mode) {
  const ModeName* m = find_kind(mode.kind);
  if (!m) return "unknown";
  std::string s = m->base;
  if (m->sided && mode.side) {
    s += '_';
    s += side_char(*mode.side);
  }
  return s;
}

}  // namespace parallax::rcss
