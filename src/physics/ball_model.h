// The ball's step and everything that pushes it: kick (with its direction/distance penalties and
// kick_rand), tackle and the goalie's catch area. Mirrors rcssserver's Player::kick/tackle/goalieCatch.
#pragma once

#include "physics/state.h"
#include "rcss/params.h"

namespace parallax::physics {

using rcss::PlayerType;
using rcss::ServerParams;

// The ball's velocity after accel and caps, before noise (the noise is ball_rand times its length).
Vec2 ball_velocity_before_noise(const ServerParams& sp, const Vec2& vel, const Vec2& accel);
// One noise-free ball step.
BallState step_ball(const ServerParams& sp, BallState b, const Vec2& accel = Vec2::Zero());
// Where the ball is after `n` free steps (closed form of the geometric series).
Vec2 ball_pos_after(const ServerParams& sp, const BallState& b, int n);
// Distance a ball with speed `speed` rolls in the limit, and the cycles it needs to cover `dist`
// (-1 when it never gets there).
double ball_travel_limit(const ServerParams& sp, double speed);
int ball_cycles_to_travel(const ServerParams& sp, double speed, double dist);

bool ball_kickable(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                   const Vec2& ball_pos);
// Effective kick power per unit of command power: kick_power_rate less the direction and
// distance penalties. 0 when the ball is not kickable.
double kick_rate(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                 const Vec2& ball_pos);
// Noise-free acceleration of `(kick power dir)`; zero when the ball is not kickable.
Vec2 kick_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                const BallState& b, double power, double dir);
// The radius of the kick noise disc (kick_rand scaled by power, position and ball speed).
double kick_max_rand(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                     const BallState& b, double power);
// The largest acceleration one kick can give the ball from here.
double max_kick_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                      const Vec2& ball_pos);

// Tackle: probability of failure (1 when the ball is behind or out of reach).
double tackle_fail_probability(const ServerParams& sp, const PlayerState& p, const Vec2& ball_pos,
                               bool foul_exponent = false);
// Noise-free acceleration of a successful `(tackle angle)` and its noise radius.
Vec2 tackle_accel(const ServerParams& sp, const PlayerState& p, const BallState& b, double angle);
double tackle_max_rand(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                       const BallState& b);

// Goalie catch: probability that `(catch dir)` catches the ball (0 outside the stretched area).
double catch_probability(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                         const Vec2& ball_pos, double dir);
// The farthest distance at which a catch can succeed.
double catchable_reach(const ServerParams& sp, const PlayerType& type);

}  // namespace parallax::physics
