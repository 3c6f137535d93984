#include "tactics/play_mode_task.h"

namespace parallax::tactics {

using K = rcss::PlayModeKind;

ModeTask mode_task(const rcss::PlayMode& mode, rcss::Side ours) {
  switch (mode.kind) {
    case K::kTimeOver: return ModeTask::kIdle;
    case K::kBeforeKickOff:
    case K::kGoal:
    case K::kFirstHalfOver: return ModeTask::kKickOffPlaces;
    case K::kPlayOn:
    case K::kDropBall:
    case K::kPause:
    case K::kHumanJudge:
    case K::kUnknown: return ModeTask::kPlay;
    case K::kPenaltySetup:
    case K::kPenaltyReady:
    case K::kPenaltyTaken:
      if (!mode.side) return ModeTask::kPenaltyBetween;
      return *mode.side == ours ? ModeTask::kPenaltyOurs : ModeTask::kPenaltyTheirs;
    case K::kPenaltyMiss:
    case K::kPenaltyScore: return ModeTask::kPenaltyBetween;
    case K::kKickOff:
    case K::kKickIn:
    case K::kFreeKick:
    case K::kCornerKick:
    case K::kGoalKick:
    case K::kIndirectFreeKick:
    case K::kPenaltyKick:
    case K::kGoalieCatchBall:
    case K::kOffside:
    case K::kFoulCharge:
    case K::kFoulPush:
    case K::kFoulMultipleAttack:
    case K::kFoulBallOut:
    case K::kBackPass:
    case K::kFreeKickFault:
    case K::kCatchFault:
    case K::kIllegalDefense: {
      const auto owner = mode.ball_owner();
      if (!owner) return ModeTask::kPlay;
      return *owner == ours ? ModeTask::kOurRestart : ModeTask::kTheirRestart;
    }
  }
  return ModeTask::kPlay;
}

const char* to_string(ModeTask t) {
  switch (t) {
    case ModeTask::kIdle: return "idle";
    case ModeTask::kKickOffPlaces: return "kick-off places";
    case ModeTask::kPlay: return "play";
    case ModeTask::kOurRestart: return "our restart";
    case ModeTask::kTheirRestart: return "their restart";
    case ModeTask::kPenaltyOurs: return "penalty ours";
    case ModeTask::kPenaltyTheirs: return "penalty theirs";
    case ModeTask::kPenaltyBetween: return "penalty between";
  }
  return "?";
}

}  // namespace parallax::tactics
