// Where the referee puts the ball when the play mode changes (rcssserver referee.cpp: awardKickIn,
// awardCornerKick, awardGoalKick, the kick-off placement, the goalie's catch in stadium.cpp), in
// our own frame. The world model moves its ball estimate there, so a ball last seen elsewhere
// (in our net after a goal, out over the line) is not kept as a ghost.
#pragma once

#include <optional>

#include "geom/vec2.h"
#include "rcss/play_mode.h"

namespace parallax::world {

struct BallPlacement {
  geom::Vec2 pos{0, 0};
  double sigma = 0.05;  // 1-sigma per axis of what the rule leaves unknown
};

struct PlacementInput {
  rcss::PlayMode mode;              // the new mode
  rcss::Side our_side = rcss::Side::kLeft;
  geom::Vec2 estimate{0, 0};        // the ball estimate when the mode changed (our frame)
  double estimate_sigma = 1.0;
  double corner_margin = 1.0;       // server::ckick_margin
  // A goalie holds the ball (the referee said goalie_catch_ball_X before this free kick): his
  // position and body in our frame, when known.
  std::optional<geom::Vec2> catcher_pos;
  double catcher_body = 0;
  double catcher_size = 0.3, ball_size = 0.085;
};

// The ball's new position, or nothing when the rule keeps the ball where it is (a free kick
// at the foul, a drop ball, play_on). The ball is at rest after every placement.
std::optional<BallPlacement> referee_ball_placement(const PlacementInput& in);

// True when in this mode the ball lies still until the taker kicks it.
bool ball_at_rest(rcss::PlayModeKind kind);

}  // namespace parallax::world
