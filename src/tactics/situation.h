// What every behaviour of one cycle needs, computed once per decision and passed on: the
// intercept table, who wins the ball, the opponent on it and where he is pressed and covered,
// which of us presses and covers, the marking assignment, our defensive line and the offside
// line we must not pass. A pure function of the world model and the formation.
#pragma once

#include <optional>
#include <vector>

#include "physics/intercept.h"
#include "tactics/formation.h"
#include "tactics/marking.h"
#include "world/world_model.h"

namespace parallax::tactics {

struct Situation {
  // The formation for this cycle's play mode and who wins the ball (formation.h shape_for).
  Shape shape = Shape::kNormal;
  physics::InterceptTable table;
  std::vector<physics::InterceptPlayer> rows;  // the table's input; self first

  int our_cycles = -1;    // fastest of our field players (the goalie aside) to the ball
  int their_cycles = -1;  // fastest opponent
  bool they_win_ball = false;  // an opponent gets the ball no later than any of our field players

  // The opponent who has or wins the ball, where he gets it, and where we press and cover him.
  std::optional<Vec2> holder;
  int holder_index = -1;   // into wm.opponents()
  Vec2 press_point = Vec2::Zero();
  Vec2 cover_point = Vec2::Zero();
  int presser = 0;  // our unum who presses the holder (0: nobody)
  int press_cycles = -1;  // the presser's lookahead (press_lookahead): 0-2 when he is goal-side now
  int cover = 0;    // our unum who covers behind the presser

  // With the ball out wide in our third (far_side_of): +1 or -1, the side of our goal away from
  // it (y > 0 or y < 0), and our defenders whose place is on that side; 0 and none otherwise.
  // They keep that side: they neither press nor cover a holder out wide near our goal, mark only
  // men on their side, and hold the line there.
  int far_side = 0;
  std::vector<int> far_keepers;

  std::vector<Assignment> marks;  // who of ours marks whom
  double defence_line_x = -52.5;  // the x our back four keep when they defend
  double offside_line_x = 52.5;   // our attackers stay behind this (their second-last, the ball)
};

// Builds the cycle's situation; `self_unum` only names our own row.
// `previous`: last cycle's situation (its marks and press plan are kept when nearly as good).
Situation build_situation(const world::WorldModel& wm, const FormationSet& formations, const Situation* previous = nullptr);

// The x our back four hold: goal-side of the ball and of the deepest attacker they must keep in
// front, never ahead of their formation line, and in front of the goal area (x >= -45.5) except
// with the ball out wide by our goal line (x < -44, |y| > 7): then down to x = -49, on the goal
// area's front, across the pull-back.
double defence_line(const Vec2& ball, double deepest_attacker_x, double formation_line_x);

// The offside line for our attackers (rcssserver OffsideRef): the furthest of the ball, their
// second-last player (of those known, x in our frame) and the half-way line.
double offside_line(double ball_x, std::vector<double> opponent_xs);

struct PressPlan {
  int presser = 0, cover = 0;
  int press_cycles = -1;  // the presser's lookahead
  Vec2 press_point = Vec2::Zero(), cover_point = Vec2::Zero();
};

// The holder, with the ball at `holder` in `their_cycles`, is assumed to dribble: along `run` at
// its speed (0.7 to 0.9 m a cycle) when he is moving (his velocity, at least 0.3 m a cycle;
// HELIOS's wingers run down the touch line, not at goal), else at 0.7 m a cycle at our goal along
// the post bisector, stopping 6 m short of it. For a player at `from`: the first cycle k of that
// run at which he can stand a step goal-side of the holder before him, and that spot. He goes
// there to stand in front of the dribble instead of chasing it. A moving holder may instead be
// met on his run (at the ball, from the side) when that comes more than three cycles sooner: the
// meeting cycle plus three, and the meeting point. Nobody in time within the lookahead: 31 plus
// his distance to the holder in metres, so that the nearest ranks first.
int press_lookahead(const Vec2& from, const Vec2& holder, int their_cycles, Vec2* spot,
                    const Vec2& run = Vec2::Zero());

// Who presses (the smallest lookahead, ties to the lower number, so every teammate computing it
// from the same positions picks the same player) and who covers (the next), with their points:
// the cover waits 5 m behind the press point on the way to our goal.
// `previous`: last cycle's plan; its presser and cover keep their tasks unless another is
// faster by more than kPressKeepCycles (the tasks had flipped between two players every few
// cycles, and each flip cost a turn).
// `box_keepers` (our centre backs): with the holder out wide near our goal (wide_near_goal) they
// neither press nor cover while anyone else can: a wide player goes out and they keep the box.
// (By the lookahead a centre back is nearly always first: the holder is assumed to dribble at
// goal, towards him.) Once the holder comes inside, they press like anyone.
PressPlan plan_press(const std::vector<std::pair<int, Vec2>>& ours, const Vec2& holder, int their_cycles,
                     const PressPlan& previous = {}, const Vec2& run = Vec2::Zero(),
                     const std::vector<int>& box_keepers = {});

// The side of our goal away from a ball out wide in our third (x < -30, |y| > 8, our frame): +1
// (y > 0) or -1; 0 elsewhere. At 110 passes to a scorer from within 12 m of our goal line and 8 m
// or more to the side (s15g, s15h), the scorer was on the far side 72 times; we had 0.55 field
// players there (x < -30, 2 m or more past the middle) and they 1.01, while on the ball's side
// we had 4.98 and they 3.35.
int far_side_of(const Vec2& ball);

// A holder at `p` is out wide near our goal: beyond the goal's width plus a few metres to the
// side, inside our last 20 m. From there HELIOS crosses or cuts back rather than shoots (g6: 110
// of 154 goals came after a pass to the shooter, most from the byline; with a centre back out at
// the corner, pressing or covering, nobody was left at the far post or the penalty spot).
bool wide_near_goal(const Vec2& p);

// The assignment for this cycle from the world model's picture.
const Assignment* my_mark(const Situation& s, int unum);

// `unum` is one of the situation's far-side keepers (Situation::far_keepers).
bool is_far_keeper(const Situation& s, int unum);

}  // namespace parallax::tactics
