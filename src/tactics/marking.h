// Man marking as pure functions: how dangerous each opponent is, where to stand to mark him, and
// which of our markers marks whom (one-to-one, minimal total cost by the Hungarian algorithm).
// Every input is a plain value and the result does not depend on the order of the lists, so
// every teammate computing it from the same picture gets the same assignment.
#pragma once

#include <vector>

#include "geom/vec2.h"

namespace parallax::tactics {

using geom::Vec2;

// An opponent as the world model knows him.
struct MarkOpponent {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double pos_sigma = 1.0;  // 1-sigma position error per axis
  int age = 0;             // cycles since seen
  int unum = 0;            // 0 when unknown
  bool goalie = false;
};

// One of ours who may mark.
struct Marker {
  int unum = 0;
  Vec2 pos = Vec2::Zero();   // where he is now
  Vec2 home = Vec2::Zero();  // his formation position for this ball
  // +1 or -1: he keeps to that side of our goal (y > 0 or y < 0) and marks nobody whose spot is
  // more than MarkingOptions::keep_side_slack the other side of its middle; 0: anywhere.
  int keep_side = 0;
};

struct MarkingOptions {
  // danger()
  double goal_near = 16.0;   // within this distance of our goal centre the goal term is full
  double goal_far = 45.0;    // beyond it the term is zero
  double free_full = 8.0;    // free space counts up to this distance to our nearest player
  double pass_range = 35.0;  // the longest pass credited to the ball holder
  double lane_slope = 0.3;   // a player s m along the pass covers lane_slope * s sideways
  double lane_full = 3.0;    // lane clearance (m) that counts as fully open
  // which opponents are marked
  double min_danger = 0.1;
  double max_x = 0.0;        // not beyond this x: their half is far from our goal
  int max_age = 30;          // not seen for longer: not marked
  // assignment cost: travel + home_weight * (home to spot) - danger_bonus * danger; a marker
  // whose every option costs more than stay_cost stays in his zone
  double home_weight = 0.5;
  double danger_bonus = 30.0;
  double stay_cost = 35.0;
  // A pair (marker, opponent by number) assigned last cycle costs this much less: marks do not
  // flip between two near-equal opponents from one cycle to the next.
  double keep_bonus = 8.0;
  double keep_side_slack = 2.0;  // Marker::keep_side
  // mark_spot()
  double shoot_dist = 22.0;  // within this distance of our goal centre he can shoot
  double lane_range = 25.0;  // ball within this of him: mark the pass lane (when not shooting)
  double near_mark = 1.5;    // goal-side distance close to our goal ...
  double far_mark = 2.5;     // ... and far from it
  double lane_mark = 3.0;    // lane mark this far from him towards the ball (at most 0.4 of it)
  double ball_lean = 1.0;    // in shooting range: weight of the ball's direction in the mark's side
  // run_ahead(): an opponent running at our goal at min_run_speed or more (m a cycle towards it)
  // is marked where he will be run_lead cycles on. His velocity is the world model's, after the
  // cycle's decay (player_decay), as the server reports it.
  double run_lead = 5.0;
  double min_run_speed = 0.3;
  double player_decay = 0.4;
};

// How dangerous `opp` is, in [0, 1]:
//   danger = G * (0.5 + 0.5 C) * (0.55 + 0.2 F + 0.25 P)
// G (goal): 1 within goal_near of our goal centre (-52.5, 0), falling linearly to 0 at goal_far.
// C (central): 1 - |angle| / 90 with the angle between the goal's normal and the line from the
//   goal centre to him (0 on the goal line).
// F (free space): distance to the nearest of `our_players`, divided by free_full, capped at 1.
// P (pass): can the ball at `ball` reach him: 0 beyond pass_range, else the lane clearance
//   min over our players of (distance to the ball->him segment - lane_slope * distance along it),
//   divided by lane_full and capped to [0, 1], times (1 - 0.5 L / pass_range) for a pass of L m.
double danger(const MarkOpponent& opp, const Vec2& ball, const std::vector<Vec2>& our_players,
              const MarkingOptions& opt = {});

// Where to mark `opp`, taken at run_ahead(opp). Goal side: on the line from him to our goal
// centre, near_mark..far_mark from him (nearer the closer he is to goal). Within shoot_dist of
// our goal with the ball within pass_range of him, the direction leans towards the ball (goal
// direction + ball_lean x ball direction, both unit): a cut-back from the byline to him crosses
// that spot, while goal-side alone left the pass to him open. Pass lane instead when the ball is
// within lane_range of him and he is not within shoot_dist of our goal: on the segment towards
// the ball, min(lane_mark, 0.4 L) from him (closer to him than to the ball). Kept on the pitch
// and out of our goal area (keep_out_of_goal_area, from him).
Vec2 mark_spot(const MarkOpponent& opp, const Vec2& ball, const MarkingOptions& opt = {});

// Where `opp` will be run_lead cycles on if he runs at our goal (opt.min_run_speed or more
// towards it), on the pitch; else where he is. Runners from midfield scored unmarked: their
// markers, sent to a spot beside where they were, trailed them into our box (a6: 34 % of marking
// cycles 8 m or more from the man marked).
Vec2 run_ahead(const MarkOpponent& opp, const MarkingOptions& opt = {});

// For each row of `cost` (all rows the same length), its column in a one-to-one assignment of
// minimal total cost, or -1 (more rows than columns, or a non-finite entry). The Hungarian
// algorithm with potentials, O(n^2 m) for n <= m; a tall matrix is solved transposed.
// Deterministic for a given matrix. Ragged input: every row -1.
std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost);

struct Assignment {
  int marker_unum = 0;
  int marker_index = -1;    // into `markers` as given
  int opponent_index = -1;  // into `opponents` as given
  int opponent_unum = 0;
  Vec2 spot = Vec2::Zero();
  double danger = 0.0;
};

// Who marks whom. Opponents are taken in a canonical order (known numbers first by number, then
// by position, velocity, age, sigma), so the result is the same whatever the order of the lists;
// the goalie, the ball holder (`holder`: index into `opponents`, -1 for none; he is pressed, not
// marked), the long unseen, those beyond max_x and those below min_danger are left out, and of
// the rest the markers.size() most dangerous are kept (ties in canonical order). `others` are our
// players who do not mark (goalie, forwards); danger()'s free space and lane use them only, so
// that taking a mark does not lower the danger that justified it. The result is sorted by marker
// number; markers left without a mark are absent. `previous`: last cycle's assignment (pairs by
// numbers), which gets opt.keep_bonus.
std::vector<Assignment> assign_marks(const std::vector<Marker>& markers,
                                     const std::vector<MarkOpponent>& opponents, const Vec2& ball,
                                     int holder, const std::vector<Vec2>& others,
                                     const MarkingOptions& opt = {},
                                     const std::vector<Assignment>& previous = {});

}  // namespace parallax::tactics
