#include "world/referee_ball.h"

#include <algorithm>
#include <cmath>

namespace parallax::world {

namespace {
// Fixed pitch geometry (ServerParam constants, not server parameters).
constexpr double kHalfLength = 52.5, kHalfWidth = 34.0;
constexpr double kGoalAreaLength = 5.5, kGoalAreaHalfWidth = 9.16;
double sign_of(double v) { return v >= 0 ? 1.0 : -1.0; }
}  // namespace

bool ball_at_rest(rcss::PlayModeKind k) {
  using K = rcss::PlayModeKind;
  switch (k) {
    case K::kBeforeKickOff: case K::kKickOff: case K::kKickIn: case K::kFreeKick:
    case K::kCornerKick: case K::kGoalKick: case K::kOffside: case K::kFoulCharge:
    case K::kFoulPush: case K::kBackPass: case K::kFreeKickFault: case K::kCatchFault:
    case K::kIndirectFreeKick: case K::kIllegalDefense: case K::kFirstHalfOver:
    case K::kDropBall:
      return true;
    default:
      return false;
  }
}

std::optional<BallPlacement> referee_ball_placement(const PlacementInput& in) {
  using K = rcss::PlayModeKind;
  const auto owner = in.mode.ball_owner();
  const bool ours = owner && *owner == in.our_side;
  const geom::Vec2& e = in.estimate;
  switch (in.mode.kind) {
    case K::kBeforeKickOff:
    case K::kKickOff:
      return BallPlacement{{0, 0}, 0.05};
    case K::kKickIn: {
      // At the crossing point, clamped to the pitch: the line is known, the x only as well as
      // the estimate was.
      const double x = std::clamp(e.x(), -kHalfLength, kHalfLength);
      return BallPlacement{{x, sign_of(e.y()) * kHalfWidth}, std::clamp(in.estimate_sigma, 0.3, 5.0)};
    }
    case K::kCornerKick: {
      if (!owner) return std::nullopt;
      const double x = (ours ? 1.0 : -1.0) * (kHalfLength - in.corner_margin);
      return BallPlacement{{x, sign_of(e.y()) * (kHalfWidth - in.corner_margin)}, 0.05};
    }
    case K::kGoalKick: {
      if (!owner) return std::nullopt;
      const double x = (ours ? -1.0 : 1.0) * (kHalfLength - kGoalAreaLength);
      return BallPlacement{{x, sign_of(e.y()) * kGoalAreaHalfWidth}, 0.05};
    }
    case K::kFreeKick:
      // After a catch the ball is held in front of the goalie (Stadium: size + ball_size along
      // his body); other free kicks are where the foul was, near where the ball is believed.
      if (in.catcher_pos)
        return BallPlacement{*in.catcher_pos + geom::polar(in.catcher_size + in.ball_size, in.catcher_body), 0.3};
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

}  // namespace parallax::world
