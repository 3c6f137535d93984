// A field player without the ball when the opponents win it: the presser goes to the point
// between the holder and our goal (close enough to force a kick), and once goal-side of him, or
// when he can take the ball, goes at it; the cover waits behind him; markers go to their marks
// (goal-side or on the pass lane); the back four keep the defensive line; nobody but the goalie
// defends inside the goal area, except the line when the ball is out wide by our goal line.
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

// Whether an urgent task's move from `self` to `target` is run at full effort: the press always;
// the others when the target is more than kHardRunDistance away or kHardRunBack nearer our
// goal line than he is (getting back, or catching up with a runner). The small steps that
// follow a mark or the line as the ball moves go at positioning power: at full power they had
// kept our defenders at the recovery threshold (a dash of about 45, half speed) for a third of
// the cycles with the ball in our part of the pitch.
constexpr double kHardRunDistance = 3.0, kHardRunBack = 1.5;
// At their restart, whether one of ours with a mark goes to it: always when his task is the mark;
// also as the cover at a restart without offside (kick-in, corner), where the man waiting deep
// behind our line is onside. At their kick-ins in our third, 15 goals in 10 matches (s17c) began
// with a long kick down the line to a forward standing in our corner (-40 to -47, 24-30 m wide),
// nobody of ours goal-side of him; our cover stood between taker and goal.
bool set_play_marks(DefenceTask task, bool no_offside);

bool run_hard(const DefenceTarget& t, const Vec2& self);

// Where `unum` goes while defending, from the cycle's situation; `home` is his formation spot.
DefenceTarget defence_target(const Situation& s, int unum, Role role, const Vec2& home, const Vec2& ball,
                             int my_ball_cycles);

}  // namespace parallax::tactics
