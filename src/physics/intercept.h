// Who reaches the ball first: for each player the smallest number of cycles after which he can
// kick (or catch) the ball on its noise-free path, turns and dashes counted by simulating the
// reach plan with the step model. The table is rebuilt every cycle from the current estimates.
#pragma once

#include <vector>

#include "physics/reach.h"
#include "physics/state.h"

namespace parallax::physics {

struct InterceptOptions {
  int max_cycles = 50;
  double control_buffer = 0.055;  // stay this far inside the kickable area (noise margin)
  double max_power = 100.0;
  // InterceptTable: race only the opponents who may be the fastest one (the decision uses no
  // other opponent's result); the others are left `raced = false`. The fastest opponent, his
  // result and every teammate's are the same as with all raced.
  bool fastest_opponent_only = false;
};

struct InterceptResult {
  int cycles = -1;  // -1: not within max_cycles
  int turns = 0;
  int dashes = 0;
  ReachMode mode = ReachMode::kTurnThenDash;
  Vec2 ball_pos = Vec2::Zero();  // where the ball is when he gets it
  PlayerCommand first;           // the plan's command for this cycle
  bool raced = true;             // false: skipped by InterceptOptions::fastest_opponent_only
};

// Ball positions at cycles 0..n (noise-free).
std::vector<Vec2> ball_path(const ServerParams& sp, const BallState& ball, int n);

// One player. `reach` overrides the control radius (e.g. a goalie's catch reach); <= 0 means
// the type's kickable area.
InterceptResult intercept(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                          const std::vector<Vec2>& path, const InterceptOptions& opt = {},
                          double reach = 0.0);

// A lower bound on intercept()'s cycles, cheaply: the first cycle at which a straight run
// from rest beyond his drift could cover the distance; -1 when none within max_cycles (then
// intercept() finds none either).
int intercept_lower_bound(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                          const std::vector<Vec2>& path, const InterceptOptions& opt = {},
                          double reach = 0.0);

// One row of the table's input: a player as the world model knows him.
struct InterceptPlayer {
  PlayerState state;
  const PlayerType* type = nullptr;  // unknown types: pass the default or fastest_type()
  bool teammate = false;
  bool self = false;
  int unum = 0;
  double reach = 0.0;  // as in intercept(); 0 = kickable area
};

class InterceptTable {
 public:
  // Recomputes everything for this cycle.
  void update(const ServerParams& sp, const BallState& ball, const std::vector<InterceptPlayer>& players,
              const InterceptOptions& opt = {});

  const std::vector<InterceptResult>& results() const { return results_; }  // same order as input
  const std::vector<Vec2>& path() const { return path_; }
  // Index into results() of the fastest teammate (self included) / opponent; -1 when none.
  int fastest_teammate() const { return fastest_teammate_; }
  int fastest_opponent() const { return fastest_opponent_; }
  int self_index() const { return self_; }
  int teammate_cycles() const;  // -1 when nobody gets there
  int opponent_cycles() const;
  int self_cycles() const;

 private:
  std::vector<Vec2> path_;
  std::vector<InterceptResult> results_;
  int fastest_teammate_ = -1, fastest_opponent_ = -1, self_ = -1;
};

// The type with the highest top speed (ties: the stronger dash), for opponents whose type is
// unknown when erring towards "he gets there first" is the safe choice.
const PlayerType& fastest_type(const ServerParams& sp, const std::vector<PlayerType>& types);
// The order fastest_type uses: true when `a` is faster than `b`.
bool faster_type(const ServerParams& sp, const PlayerType& a, const PlayerType& b);

}  // namespace parallax::physics
