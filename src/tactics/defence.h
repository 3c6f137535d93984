// A field player without the ball when the opponents win it: the presser goes to the point
// between the holder and our goal (close enough to force a kick), and once goal-side of him, or
// when he can take the ball, goes at it; the cover waits behind him; markers go to their marks
// (goal-side or on the pass lane); the back four keep the defensive line; nobody but the goalie
// defends inside the goal area.
#pragma once

#include <optional>

#include "tactics/formation.h"
#include "tactics/situation.h"
#include "world/world_model.h"

namespace parallax::tactics {

enum class DefenceTask { kPress, kCover, kMark, kLine, kZone };
const char* to_string(DefenceTask t);

struct DefenceTarget {
  DefenceTask task = DefenceTask::kZone;
  Vec2 pos = Vec2::Zero();
  bool urgent = false;      // run at full effort
  bool take_ball = false;   // the presser can reach the ball itself: intercept instead
};

// Where `unum` goes while defending, from the cycle's situation; `home` is his formation spot.
DefenceTarget defence_target(const Situation& s, int unum, Role role, const Vec2& home, const Vec2& ball,
                             int my_ball_cycles);

}  // namespace parallax::tactics
