// Where a touch we cannot take back sends the ball: a tackle, a goalie's clearance.
// A won tackle: A tackle is a kick we cannot take back: the tackler is frozen
// for tackle_cycles, and the ball leaves with the server's tackle acceleration (strongest straight
// ahead, none straight back, weaker when the ball is off his body's axis) added to its velocity.
// So it is aimed like a kick: every direction's ball is raced with the ball race (the tackler
// left out, the tackle's own noise on the path) and scored with the field evaluation, an own goal
// as a goal against.
#pragma once

#include <vector>

#include "physics/state.h"
#include "rcss/params.h"
#include "tactics/on_ball_actions.h"

namespace parallax::tactics {

struct TackleAim {
  double angle = 0.0;        // the command's argument: degrees relative to the body
  Vec2 vel = Vec2::Zero();   // the ball's velocity after it (noise-free, capped at the top speed)
  OnBallAction outcome;      // the race's verdict, scored like a kick
};

// Of the velocities `vels` a ball may leave the holder with in one touch now, the best by the
// race (the holder left out); `index` is -1 for none.
struct TouchChoice {
  int index = -1;
  OnBallAction outcome;
};
TouchChoice best_touch(const RaceField& field, const HolderState& state, const std::vector<Vec2>& vels);

// A clearance in one kick: every `step_deg` degrees, at the fastest one kick gives the ball
// from where it is (state.kick_accel added to its velocity), the best by the race. The ball's
// velocity after the kick; zero when no kick moves it.
Vec2 best_one_kick(const RaceField& field, const HolderState& state, OnBallAction* outcome = nullptr,
                   double step_deg = 10.0);

// The best direction every `step_deg` degrees round the body. `tackler` indexes the field's
// players; `max_rand` is the tackle noise's radius (physics::tackle_max_rand).
TackleAim aim_tackle(const RaceField& field, int tackler, const physics::PlayerState& me,
                     const physics::BallState& ball, double max_rand, double step_deg = 10.0);

}  // namespace parallax::tactics
