// The actions a player with the ball can take, each simulated with the ball race and scored with
// the field evaluation: passes straight to a teammate, leading him into the space in front of
// him and through behind the defence, each at several speeds; kicks into space (a clearance);
// dribbles (a kick ahead, then dashes after it, the ball out of every opponent's reach on the
// way); shots at points along the goal mouth with the chance the ball crosses the line before the
// goalie or a defender gets it; holding the ball.
#pragma once

#include <vector>

#include "tactics/ball_race.h"
#include "tactics/field_value.h"

namespace parallax::tactics {

enum class OnBallKind { kPass, kThrough, kSpace, kDribble, kShot, kHold };
inline constexpr int kOnBallKinds = 6;
const char* on_ball_kind_name(OnBallKind k);

// Who has the ball and how he can kick it.
struct HolderState {
  int holder = -1;            // index into the field's players
  Vec2 ball = Vec2::Zero();
  Vec2 ball_vel = Vec2::Zero();
  double kick_accel = 2.7;    // the largest acceleration one kick gives the ball from where it is
  std::optional<double> body; // the holder's body, when known
  int elapsed = 0;            // cycles since the decision (a chain's later steps)
  bool can_dribble = true;    // false for a restart's taker (a dash and then a touch is a fault)
  bool can_hold = true;
  int held_cycles = 0;        // cycles he has held the ball in a row (each makes holding dearer)
  double offside_x = 52.5;    // teammates beyond this may not receive a forward ball
  bool goal_kick = false;     // our goal kick: nobody plays the ball inside our penalty area
};

struct OnBallAction {
  OnBallKind kind = OnBallKind::kHold;
  Vec2 target = Vec2::Zero();  // where the kick aims (the ball's direction); a dribble's end
  double speed = 0.0;          // the ball's speed right after the (last) kick
  int kicks = 1;
  int receiver = -1;           // intended teammate (players index), -1 for none
  // The outcome of the race: the teammate who controls it (or we, after a dribble), when and where.
  int next_holder = -1;
  int cycles = 0;
  Vec2 end = Vec2::Zero();
  double chance = 0.0;         // we keep it (a shot: it is a goal)
  Vec2 lost_at = Vec2::Zero(); // where they get it when it fails
  double success_value = 0.0;  // FieldValue::ours(end), less the time it took (a shot: kGoal)
  double failure_value = 0.0;  // FieldValue::theirs(lost_at)
  double value = 0.0;          // expected: chance * success + (1 - chance) * failure
};

struct ActionOptions {
  bool passes = true, through = true, space = true, dribbles = true, shots = true, hold = true;
  bool lead = true;                // leading passes besides the straight ones
  int dribble_dirs = 8;            // directions of a dribble, evenly spread
  double shot_range = 32.0;        // shots only from this close to their goal
  // A later step: each opponent's region grows by this much per elapsed cycle, up to the cap
  // (they move towards the ball meanwhile, but not all of them straight at it).
  double opponent_growth = 0.2;
  double opponent_growth_max = 2.5;
};

// Every candidate from `state`, evaluated. The field's players are taken as they are now; in a
// chain's later step, `state.elapsed` cycles have passed and the opponents' regions grow.
std::vector<OnBallAction> generate_actions(const RaceField& field, const HolderState& state,
                                           const ActionOptions& opt = {});

// A ball kicked from `from` with `vel`, left alone, crosses our goal line between the posts (and
// a ball's noise beside them). A kick or tackle on such a path that fails is a goal against, not
// a ball lost where they meet it.
bool heads_into_our_goal(const Vec2& from, const Vec2& vel, double decay);

// The single evaluations (exposed for tests and the benchmark).
OnBallAction evaluate_kick(const RaceField& field, const HolderState& state, OnBallKind kind,
                           const Vec2& target, double speed, int receiver);
// A ball that leaves the holder with velocity `vel` in one touch now (a tackle, say), raced from
// the next cycle on: nobody else plays it in the cycle it is touched.
OnBallAction evaluate_touch(const RaceField& field, const HolderState& state, OnBallKind kind, const Vec2& vel,
                            int receiver);
OnBallAction evaluate_dribble(const RaceField& field, const HolderState& state, double dir, int dash_cycles);
OnBallAction evaluate_shot(const RaceField& field, const HolderState& state, double goal_y);
OnBallAction evaluate_hold(const RaceField& field, const HolderState& state);

// The chance a shot with this first velocity scores: the product over opponents of the chance
// the ball crosses the line before he controls it (the goalie with his catch reach).
double shot_chance(const RaceField& field, const Vec2& ball, const Vec2& vel, int delay, int skip, int* goal_cycle);

// The field with every opponent's region grown for `elapsed` cycles.
RaceField grown_field(const RaceField& field, int elapsed, double growth, double max_growth);

}  // namespace parallax::tactics
