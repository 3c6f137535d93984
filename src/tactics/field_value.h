// The on-ball search's field evaluation: what it is worth to us that the ball is at a point, with
// us or with them. Units are metres of progress: a ball we keep at x is worth x, plus a bonus
// that grows near their goal (where shots come from), plus the worth of having the ball at all;
// a ball they win is worth minus what the same spot is worth to them (the pitch mirrored).
//
//   value(p)  = p.x + kShotZone * exp(-d^2 / (2 * kShotZoneSigma^2)) - kWing * max(0, |p.y| - 22)
//               with d the distance from p to the centre of their goal
//   ours(p)   = value(p) + kPossession * share(p.x),  share(x) = clamp((x + 52.5) / kShareLength, 0, 1)
//   theirs(p) = -(value(-p.x, p.y) + kPossession)
//   a goal    = kGoal
//
// The ball we keep deep in our half is worth less than its spot says: measured in 7 matches
// against HELIOS base (k1), 31 % of our possessions that started 0-15 m from our goal line were
// followed by a goal against within 100 cycles, against 7 % of theirs that started at the
// halfway line (ours 19 % at 15-30 m, 12 % at 30-45 m, 1 % at halfway). So the worth of having
// the ball grows from nothing at our goal line to the full kPossession at x = 15: a long ball
// out of our third that they win in midfield can beat a pass kept near our goal.
//
// So at the centre spot keeping the ball is +23 and losing it -30; losing it at our penalty
// spot is -94, at theirs +11.5; a pass from (0, 0) to (30, 0) that arrives is worth 30 m more
// plus 9.7 of shot zone and 6.7 of possession. A shot is worth chance * kGoal + (1 - chance) * theirs(where it ends).
#pragma once

#include <algorithm>

#include "geom/vec2.h"

namespace parallax::tactics {

using geom::Vec2;

struct FieldValue {
  static constexpr double kShotZone = 30.0;
  static constexpr double kShotZoneSigma = 15.0;
  static constexpr double kWing = 0.3;
  static constexpr double kPossession = 30.0;
  static constexpr double kShareLength = 67.5;  // our goal line to x = 15
  static constexpr double kGoal = 200.0;
  static constexpr double kPerCycle = 0.15;  // each cycle an action takes lets them regroup

  static double value(const Vec2& p);
  static double ours(const Vec2& p) { return value(p) + kPossession * possession_share(p.x()); }
  static double possession_share(double x) { return std::clamp((x + 52.5) / kShareLength, 0.0, 1.0); }
  static double theirs(const Vec2& p) { return -(value(Vec2(-p.x(), p.y())) + kPossession); }
};

}  // namespace parallax::tactics
