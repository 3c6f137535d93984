// Where a won tackle sends the ball. A tackle is a kick we cannot take back: the tackler is frozen
// for tackle_cycles, and the ball leaves with the server's tackle acceleration (strongest straight
// ahead, none straight back, weaker when the ball is off his body's axis) added to its velocity.
// So it is aimed like a kick: every direction's ball is raced with the ball race (the tackler
// left out, the tackle's own noise on the path) and scored with the field evaluation, an own goal
// as a goal against.
#pragma once

#include <optional>

#include "physics/state.h"
#include "rcss/params.h"
#include "tactics/on_ball_actions.h"

namespace parallax::tactics {

struct TackleAim {
  double angle = 0.0;        // the command's argument: degrees relative to the body
  Vec2 vel = Vec2::Zero();   // the ball's velocity after it (noise-free, capped at the top speed)
  OnBallAction outcome;      // the race's verdict, scored like a kick
};

// The best direction every `step_deg` degrees round the body. `tackler` indexes the field's
// players; `max_rand` is the tackle noise's radius (physics::tackle_max_rand).
TackleAim aim_tackle(const RaceField& field, int tackler, const physics::PlayerState& me,
                     const physics::BallState& ball, double max_rand, double step_deg = 10.0);

// A pass of theirs going by: the ball out of our kickable area but in front of us within the
// tackle's reach, with no opponent at it. Tackled (the tackle's kick deflects it) when the tackle
// is nearly sure (fail at most kDeflectMaxFail), the ball is moving (kDeflectMinSpeed m a cycle
// or more), it is in our half (x < 0, our frame), and an opponent gets to it no later than any
// of our field players (Situation::they_win_ball). In 200 goals against (a5, a6), 20 of the passes to the scorer went through the
// tackle area of one of ours at 0.3 or better (13 at 0.7), and 3 through a kickable area.
inline constexpr double kDeflectMaxFail = 0.25;
inline constexpr double kDeflectMinSpeed = 0.5;
bool deflect_pass(double fail, const Vec2& ball, double ball_speed, bool they_win_ball);

// Whether the referee may charge our tackle as a foul (rcssserver Referee::checkFoul, called with
// foul_detect_probability): an opponent with the ball in his kickable area who dashed this cycle
// stands between tackler and ball, nearer than the ball, in front along the line to it within
// both players' sizes, his body within 90 degrees of that line (we tackle through his back).
// His dash and, when unknown, his body are taken as the worst case; `margin` widens the band for
// our estimate's error. In our penalty area the charge is an indirect free kick there: 4 of the 7
// such fouls in 20 matches (s17a, s17b) were followed by a goal.
bool tackle_may_be_charged(const Vec2& tackler, const Vec2& ball, const Vec2& opp, std::optional<double> opp_body,
                           double opp_kickable, double sizes, double margin);

}  // namespace parallax::tactics
