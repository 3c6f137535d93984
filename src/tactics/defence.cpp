// Defending without the ball; see defence.h.
#include "tactics/defence.h"

#include <algorithm>
#include <cmath>

#include "tactics/goalie_geometry.h"

namespace parallax::tactics {

const char* to_string(DefenceTask t) {
  switch (t) {
    case DefenceTask::kPress: return "press";
    case DefenceTask::kCover: return "cover";
    case DefenceTask::kMark: return "mark";
    case DefenceTask::kLine: return "line";
    case DefenceTask::kZone: return "zone";
  }
  return "?";
}

namespace {
const Vec2 kOurGoal(-52.5, 0.0);
// Marks and the line matter most near our goal: run at full effort within this distance.
constexpr double kUrgentGoalDistance = 40.0;
// The presser goes for the ball when he gets there at most this many cycles after the holder
// (HELIOS base's chase rule allows 3).
constexpr int kTakeBallMargin = 1;
// A presser whose press lookahead is at most this is goal-side of the holder now: he engages.
constexpr int kEngageCycles = 2;
// A far-side keeper's line spot is at least this far to his side of the middle of our goal.
constexpr double kFarLineY = 3.0;
}  // namespace

bool set_play_marks(DefenceTask task, bool no_offside) {
  return task == DefenceTask::kMark || (no_offside && task == DefenceTask::kCover);
}

bool run_hard(const DefenceTarget& t, const Vec2& self) {
  if (!t.urgent) return false;
  if (t.task == DefenceTask::kPress) return true;
  return geom::dist(self, t.pos) > kHardRunDistance || t.pos.x() < self.x() - kHardRunBack;
}

DefenceTarget defence_target(const Situation& s, int unum, Role role, const Vec2& home, const Vec2& ball,
                             int my_ball_cycles) {
  DefenceTarget t;
  t.pos = home;
  if (s.they_win_ball && unum == s.presser) {
    t.task = DefenceTask::kPress;
    t.pos = s.press_point;
    t.urgent = true;
    // When he gets to the ball hardly later than the holder, going for the ball is the press.
    t.take_ball = my_ball_cycles >= 0 && my_ball_cycles <= s.their_cycles + kTakeBallMargin;
    // Already goal-side of him: at the ball, into tackle range, instead of waiting in front of a
    // dribbler who then dribbles past or passes at leisure (matches: wingers ran 20 m along our
    // box with a presser a few metres off, standing on his point).
    if (!t.take_ball && s.press_cycles >= 0 && s.press_cycles <= kEngageCycles && s.holder) t.pos = *s.holder;
    return t;
  }
  if (s.they_win_ball && unum == s.cover) {
    t.task = DefenceTask::kCover;
    t.pos = keep_out_of_goal_area(s.cover_point, home);
    t.urgent = geom::dist(ball, kOurGoal) < kUrgentGoalDistance;
    return t;
  }
  if (const Assignment* a = my_mark(s, unum)) {
    t.task = DefenceTask::kMark;
    t.pos = keep_out_of_goal_area(a->spot, home);
    t.urgent = geom::dist(a->spot, kOurGoal) < kUrgentGoalDistance;
    return t;
  }
  if (role == Role::kDefender) {
    t.task = DefenceTask::kLine;
    t.pos = Vec2(std::min(home.x(), s.defence_line_x), home.y());
    // Squeeze towards the ball's side: the line stays compact across the pitch.
    t.pos.y() = 0.7 * home.y() + 0.3 * std::clamp(ball.y(), -20.0, 20.0);
    // A far-side keeper holds his side of our goal, the far post at least.
    if (is_far_keeper(s, unum))
      t.pos.y() = s.far_side * std::max(s.far_side * t.pos.y(), kFarLineY);
    // Out of the goal area, unless the line itself is in it (the ball out wide by our goal
    // line, defence_line): then on the goal area's front, across the pull-back's path.
    if (s.defence_line_x > kGoalAreaX) t.pos = keep_out_of_goal_area(t.pos, home);
    t.urgent = geom::dist(ball, kOurGoal) < kUrgentGoalDistance;
    return t;
  }
  t.task = DefenceTask::kZone;
  if (role == Role::kMidfielder) {
    // Midfielders without a mark screen in front of the line, between ball and goal.
    const Vec2 screen = kOurGoal + (ball - kOurGoal) * 0.6;
    const double w = std::clamp((10.0 - ball.x()) / 40.0, 0.0, 0.5);
    t.pos = (1.0 - w) * home + w * screen;
    t.pos.x() = std::max(t.pos.x(), s.defence_line_x + 2.0);
  }
  t.pos = keep_out_of_goal_area(t.pos, home);
  return t;
}

}  // namespace parallax::tactics
