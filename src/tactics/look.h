// What the view policy (view_policy.h) is given each cycle: every object the world model knows,
// its error now and how fast that grows, weighted by how much this cycle's decisions need it.
// The ball counts most, more near us and when a player can kick it; opponents near the ball,
// near our goal while we defend, and the one we mark; teammates ahead when we have the ball.
#pragma once

#include <vector>

#include "tactics/view_policy.h"
#include "world/world_model.h"

namespace parallax::tactics {

// Cycles without seeing or hearing of the ball after which it is lost: the view sweeps for it
// instead of looking at its estimate.
inline constexpr int kBallLostAfter = 12;
inline bool ball_tracked(const world::WorldModel& wm) {
  return wm.ball().known() && wm.ball().info_age() <= kBallLostAfter;
}

struct LookNeeds {
  int mark_opponent = -1;  // index into wm.opponents() of the opponent we mark (-1: none)
  bool we_attack = false;  // we have the ball or win it first
  bool goalie_guard = false;  // the goalie with the ball near our goal: the ball above all
  bool on_ball = false;  // in play, the ball at our feet or ours within kOnBallSoonCycles
};

// Cycles to the ball within which the fastest of us counts as on the ball (LookNeeds::on_ball).
inline constexpr int kOnBallSoonCycles = 2;

// The weights (see look.cpp for the numbers and why); the ball only while ball_tracked.
std::vector<ViewTarget> view_targets(const world::WorldModel& wm, const LookNeeds& needs);

}  // namespace parallax::tactics
