// Geometry of our goal for the goalie and the defenders, as pure functions of plain values: where
// the goalie stands when no shot is coming, whether a ball is a shot on our goal, the earliest
// cycle he can catch (or kick away) it, the catch rules and the server's catch probability.
// Our frame: our goal line is x = -52.5, the posts at y = +-7.01.
#pragma once

#include <optional>
#include <vector>

#include "geom/vec2.h"
#include "physics/reach.h"
#include "physics/state.h"
#include "rcss/params.h"

namespace parallax::tactics {

using geom::Vec2;

// Our goal and its areas (rcssserver's field constants, our frame).
constexpr double kGoalLineX = -52.5;
constexpr double kGoalHalfWidth = 7.01;
constexpr double kGoalAreaX = -47.0;          // goal_area_length 5.5 in front of the line
constexpr double kGoalAreaHalfWidth = 9.16;
constexpr double kPenaltyAreaX = -36.0;       // penalty_area_length 16.5
constexpr double kPenaltyAreaHalfWidth = 20.16;

// `p` moved onto the pitch (|x| <= 52.5, |y| <= 34).
Vec2 clamp_to_pitch(const Vec2& p);

// True when `p` is strictly inside our goal area grown by `margin` on its open sides.
bool in_our_goal_area(const Vec2& p, double margin = 0.0);

// `p` if it is outside our goal area (grown by `margin`); otherwise the nearest point just out of
// it: where the segment from `from` to `p` enters the area when `from` is outside, else the
// nearest point of the area's front (x = -47) or side (|y| = 9.16) edge.
Vec2 keep_out_of_goal_area(const Vec2& p, const Vec2& from, double margin = 0.1);

// The server's penalty-area test for a catch (Referee::inPenaltyArea: the area grown by the ball
// size, since a ball partly inside counts), shrunk by `margin` on the three field sides.
bool ball_in_our_penalty_area(const rcss::ServerParams& sp, const Vec2& ball, double margin = 0.0);

// Where the bisector of the angle under which `ball` sees our posts meets the goal line (by the
// bisector theorem it splits the posts in the ratio of the ball's distances to them).
Vec2 posts_bisector_point(const Vec2& ball);

struct GuardOptions {
  double depth_rate = 0.2;   // depth per metre of ball distance (plus depth_base)
  double depth_base = 0.5;
  double max_depth = 6.0;    // never farther out than this
  double max_fraction = 1.0 / 3.0;  // nor farther than this share of the ball distance
  double min_x = -52.0;      // at least 0.5 m in front of the goal line
};

// The goalie's spot when no shot is on its way. Rule: on the bisector of the post angle seen from
// the ball, at depth d from the bisector's goal-line point G measured along the bisector, with
//   d = min(max_depth, max_fraction * D, depth_base + depth_rate * D) * (0.4 + 0.6 * cos(phi)),
// D = |ball - G| and phi the bisector's angle to the goal's normal. So d grows with the ball's
// distance, and stays small for a close ball (D/3: he can still reach the far-post side of the
// line before a shot from there arrives) and for a wide one (cos(phi) -> 0). Finally x >= min_x:
// slid along the bisector when that costs at most 1 m of extra depth, else clamped.
Vec2 goalie_guard_point(const Vec2& ball, const GuardOptions& opt = {});

// How many cycles a goalie at rest needs to get within `reach` of a point, by the point's offset
// in his body frame (x along his body, y to his left): full dashes in one fixed direction, the
// best of every 5 degrees (v18+ dash directions: a side dash at side_dash_rate, a back dash at
// back_dash_rate, so a goalie across the goal steps forward faster than backward), no turn.
// The cycles are fractional: a point reached part way through a cycle's move (interpolated),
// so that margins compare smoothly. Built once per player type; kUnreachable for offsets beyond
// the table (about 14 m).
class GoalieReachTable {
 public:
  static constexpr int kUnreachable = 99;
  GoalieReachTable() = default;  // empty: every offset is kUnreachable
  GoalieReachTable(const rcss::ServerParams& sp, const rcss::PlayerType& type, double reach);
  double cycles(const Vec2& offset_body) const;  // to 0.01
  int type_id() const { return type_id_; }
  bool empty() const { return cells_.empty(); }

 private:
  static constexpr double kStep = 0.1;
  static constexpr int kHalfCells = 140;  // 14 m each way
  static constexpr int kSide = 2 * kHalfCells + 1;
  static bool in_table(long ix, long iy) {
    return ix >= -kHalfCells && ix <= kHalfCells && iy >= -kHalfCells && iy <= kHalfCells;
  }
  static std::size_t index(long ix, long iy) {
    return static_cast<std::size_t>((ix + kHalfCells) * kSide + (iy + kHalfCells));
  }
  int type_id_ = -1;
  std::vector<unsigned short> cells_;  // hundredths of a cycle
};

struct MinimaxGuardOptions {
  double shot_speed = 3.0;               // the fastest shot (ball_speed_max)
  double decay = 0.94;                   // ball_decay
  // The band of depths tried: farther out, a pass across the box leaves the goal open.
  double min_x = -52.0, max_x = -48.5;
  double max_ball_dist = 30.0;           // farther away a shot is no threat
  int targets = 15;                      // aims spread over the goal mouth
};

struct GuardSpot {
  Vec2 pos = Vec2::Zero();
  double body = 90.0;     // +-90: across the goal
  double margin = -GoalieReachTable::kUnreachable;  // the worst aim's margin in cycles
  double score = -1e9;    // margin plus the tie-breaks: what the search maximised
};

// Shots at shot_speed from a ball at every aim spread over the goal mouth (posts less 0.3 m),
// each as the ball's positions at cycles 1, 2, ... while in front of the goal line; and how a
// goalie standing somewhere would fare against them.
class ShotAims {
 public:
  ShotAims(const Vec2& ball, const MinimaxGuardOptions& opt = {});
  struct Margins {
    double worst = 0.0;  // of the aims, the least margin
    double mean = 0.0;   // over the aims (not filled when worst fell below give_up_below)
  };
  // An aim's margin for a goalie at rest at `at`, body `body`: the best over the path's points
  // k = 1, 2, ... of (k - 1: the dashes he has, a cycle going to seeing the kick) less the
  // cycles `table` says he needs to get there. Stops as soon as worst < give_up_below.
  Margins margins(const Vec2& at, double body, const GoalieReachTable& table,
                  double give_up_below = -1e9) const;

 private:
  std::vector<std::vector<Vec2>> paths_;
};

// The band for a ball at `ball`: from a wide angle near our goal line (60 degrees or more off
// the goal's axis, within 20 m of its centre) he stands 2-2.7 m in front of the line (HELIOS
// base's goalie 2.7 m), across the goal area where the winger's pull-back goes: on the line
// (within a metre of it, session 22), 12 of 75 goals after a pass had come from pull-backs that
// went by 2-5 m in front of him (s24j, s25a). With the line's change of 7def6d1, 5.30 +- 0.69
// goals against in 30 matches (s25j-l), as before: no effect seen. The band ends 1.5 m
// goal-side of the ball: with the ball deeper than x = -49 it is empty and minimax_guard keeps
// the bisector rule's spot (goalie_guard_point) on his line, where most pull-backs start.
MinimaxGuardOptions guard_band(const Vec2& ball);

// The goalie's spot when the ball is near enough to shoot, for a goalie standing with his body
// at `body` (+90 or -90, across the goal): of the band min_x <= x <= max_x, |y| <= 7 (0.5 by
// 0.25 m), the spot with the best worst margin over
// ShotAims(ball), with small tie-breaks
// (within 0.1 cycle): a better mean margin, nearer the posts' bisector, deeper. Facing one way
// he steps forward faster than he backs, so the spot lies a little towards his back.
GuardSpot minimax_guard(const Vec2& ball, double body, const GoalieReachTable& table,
                        const MinimaxGuardOptions& opt = {});

// A point on the segment from the ball holder to `goal` (our goal centre, or
// posts_bisector_point(holder)) at `distance` m from the holder (clamped to the segment), kept
// out of our goal area for a field player.
Vec2 blocking_point(const Vec2& holder, const Vec2& goal, double distance);

struct ShotOnGoal {
  int cycle = -1;              // first cycle the ball is over the line (when the server scores)
  Vec2 point = Vec2::Zero();   // where its path crosses x = -52.5
  std::vector<Vec2> path;      // ball positions at cycles 0..cycle
};

// Steps the ball noise-free (physics::step_ball: pos += vel, vel *= ball_decay) until it is over
// our goal line (x < -52.5 - ball_size, the server's test in Referee::crossGoalLine) with its path
// there within the posts (|y| <= 7.01 + ball_size; the server allows goal_post_radius 0.06).
// nullopt when it stops, leaves the pitch elsewhere first or needs more than max_cycles. The
// server's goal-post collisions are not modelled.
// `vel` is the velocity of the next step, as in physics::BallState.
std::optional<ShotOnGoal> predict_shot(const rcss::ServerParams& sp, const Vec2& pos,
                                       const Vec2& vel, int max_cycles = 80);

struct SaveOptions {
  // Catch only where the server's catch probability is at least this (librcsc's
  // min_catch_probability idea; the server itself has no such parameter).
  double min_catch_probability = 0.9;
  double catch_margin = 0.1;   // stay this far inside the catch radius (noise)
  double kick_margin = 0.055;  // and inside the kickable area
  double area_margin = 0.3;    // the ball must be this far inside the penalty area to catch
  bool may_catch = true;       // false: the rules forbid it (catch_allowed), only kick away
  double max_power = 100.0;
};

struct GoalieSave {
  // Cycles from now: he moves (first, ...) in cycles 0..cycle-1 and sends the catch or kick in
  // cycle `cycle`, when the server checks the ball at path[cycle] (Player::goalieCatch runs on
  // the command, before the step).
  int cycle = -1;
  Vec2 target = Vec2::Zero(); // the ball's position at that cycle, on the shot path
  bool catch_ball = false;    // a catch; false: only a kick-away (kickable area)
  double catch_probability = 0.0;  // at the reached position, when catch_ball
  physics::ReachMode mode = physics::ReachMode::kTurnThenDash;
  physics::PlayerCommand first;    // this cycle's command of the plan (kNone when cycle is 0)
};

// Of the cycles t < shot.cycle at which the goalie, moving with the reach model (omni-dash first,
// then auto, turn-then-dash last: a plan that starts with a turn is re-made before it dashes), ends within his catch radius of the
// ball's position at t (or, failing that, within his kickable area), the one whose ball
// position is nearest to him now (the least movement, the most room for error in the estimated
// path); a catch beats a kick-away. nullopt when no cycle works.
std::optional<GoalieSave> plan_save(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                                    const physics::PlayerState& goalie, const ShotOnGoal& shot,
                                    const SaveOptions& opt = {});

// Who kicked (or tackled) the ball; touches without a kick do not count (rcssserver CatchRef).
// kBoth: a teammate and an opponent at the ball in the same cycle; the server then forgets both
// kickers (CatchRef::kickTaken), so a catch is legal, but not after the goalie's own kick that
// follows (his kick then has no opponent's before it).
enum class Kicker { kNone, kOpponent, kTeammate, kSelf, kBoth };

// True when a player at `player` has just kicked the ball (at `ball`, moving at `ball_vel`):
// it is close to him (2.5 m) and moving away from him faster than 0.8 m a cycle. A pass is not
// the passer's to chase (he would be the fastest to a slow pass he has just played).
bool just_kicked_by(const Vec2& player, const Vec2& ball, const Vec2& ball_vel);

struct CatchSituation {
  bool play_on = false;
  Vec2 ball = Vec2::Zero();
  int cycles_since_catch = 1000;  // since the last catch *attempt* (the ban starts with any)
  Kicker last_kicker = Kicker::kNone;
  Kicker kicker_before_last = Kicker::kNone;
};

// Whether a catch now is legal: play_on, the ball inside our penalty area by `margin`, the
// catch ban over (cycles_since_catch >= catch_ban_cycle) and no back pass: the last kick by a
// teammate, or by the goalie himself unless an opponent kicked just before (CatchRef::ballCaught).
bool catch_allowed(const rcss::ServerParams& sp, const CatchSituation& s, double margin = 0.3);

struct CatchChance {
  double probability = 0.0;
  double dir = 0.0;  // the catch command's direction (relative to the body) that achieves it
};

// The best the goalie can do with one `(catch dir)` from here over dir in
// [min_catch_angle, max_catch_angle]; see catch_probability.
CatchChance best_catch(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                       const Vec2& goalie_pos, double body_deg, const Vec2& ball);

// The server's catch success probability (Player::goalieCatch, rcssserver 18/19), for the best
// catch direction. With L = catchable_area_l, s = catchable_area_l_stretch,
// l_max = L * s, l_min = L * (2 - s), w = catchable_area_w and (x, y) the ball relative to the
// goalie rotated by -(body + dir): 0 unless 0 <= x <= l_max and |y| <= w/2; catch_probability
// when x <= l_min; else catch_probability * (1 - (x - l_min) / (l_max - l_min)).
double catch_probability(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                         const Vec2& goalie_pos, double body_deg, const Vec2& ball);

// The largest distance at which a catch direction reaches probability `p`; 0 when the server's
// catch_probability is below p.
double catch_radius(const rcss::ServerParams& sp, const rcss::PlayerType& type, double p);

}  // namespace parallax::tactics
