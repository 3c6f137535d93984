// Who gets a kicked ball first: the ball is stepped with the server's decay, and for every player
// the first cycle at which he can be within his control radius of it, from a per-type table of
// how far full dashes carry a player from rest (one or two turn cycles added when his body points
// away). An opponent is planned against his whole uncertainty region (his distance shrinks by its
// radius), a teammate against the far side of his (it grows), and the ball's own spread (our
// estimate's error and the kick noise, growing along the path) is added to the opponents' reach.
// Plain values in, plain values out: the on-ball search runs hundreds of these per decision.
#pragma once

#include <optional>
#include <vector>

#include "geom/vec2.h"
#include "rcss/params.h"

namespace parallax::tactics {

using geom::Vec2;

// Distance a player of one type covers from rest with full forward dashes, per cycle count.
class RunProfile {
 public:
  static constexpr int kMaxCycles = 60;
  RunProfile() = default;
  RunProfile(const rcss::ServerParams& sp, const rcss::PlayerType& type);
  double dist(int cycles) const;  // 0 for cycles <= 0; grows by the top speed beyond the table
  double speed_max() const { return speed_max_; }

 private:
  std::vector<double> dist_;
  double speed_max_ = 1.0;
};

struct RacePlayer {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  std::optional<double> body;  // global degrees, when known
  const RunProfile* run = nullptr;
  double decay = 0.4;          // the type's player_decay (for the drift of his velocity)
  double inertia = 5.0;        // the type's inertia_moment (how far one turn gets when moving)
  double control = 1.085;      // kickable area, or the goalie's catch reach in his area
  double uncertainty = 0.0;    // radius of the region he may be in (m)
  bool teammate = false;
  bool self = false;
  bool goalie = false;
  bool offside = false;        // a teammate who may not play a forward ball now
  int unum = 0;
};

// Everything the race needs besides the ball: the players and the ball's spread.
struct RaceField {
  const rcss::ServerParams* sp = nullptr;
  std::vector<RacePlayer> players;
  double ball_error = 0.0;     // our ball position error (m, added to opponents' reach)
  double kick_noise = 0.0;     // the kick's velocity noise radius (m/cycle), grows with the path
};

struct RaceResult {
  int mate_cycle = -1, mate = -1;  // first teammate (index into players) and his cycle
  int opp_cycle = -1, opp = -1;    // first opponent
  int out_cycle = -1;              // the ball leaves the pitch (over a line, goal included)
  Vec2 mate_ball = Vec2::Zero(), opp_ball = Vec2::Zero(), out_ball = Vec2::Zero();
  Vec2 last_ball = Vec2::Zero();   // where the ball was when the race stopped
  int goal_cycle = -1;             // crosses their goal line between the posts
  double goal_y = 0.0;
};

struct RaceOptions {
  int horizon = 45;       // cycles followed
  int delay = 0;          // cycles before the ball starts (more kicks): everybody moves meanwhile
  int skip = -1;          // a player index left out (the kicker of a dribble, say)
  bool mates = true;      // teammates race too (false: only opponents, e.g. a dribble)
  int follow = 4;         // after the first arrival, how many more cycles to look for the other side
  // Cycles the ball travels before a teammate may take it: one standing by the kick (two of ours
  // at the ball) does not receive a kick meant to travel, he has no cycle to see it coming.
  int mate_min_step = 0;
  // Cycles a teammate loses before he runs for a kicked ball: he learns of the kick from the
  // kicker's say or his next look at the ball, a cycle on at best.
  int mate_reaction = 0;
  // An opponent who has the ball in his control now does not take it before the kick: the kick is
  // contested, and the server sums the kicks of one cycle (Ball::push), so ours goes on its way
  // as much as his (the caller weighs that chance).
  bool contest_now = false;
  // Our goal kick: nobody plays the ball before it leaves our penalty area (the mode stays
  // goal_kick until then: our players keep their set-play places, an opponent's touch has it
  // retaken). Without it the race gave the goalie's pass to a teammate it passed 2 m from in
  // our area, at 0.99, and HELIOS took it on the edge of the area (s19c).
  bool our_area_closed = false;
};

// Whether player `p` can control a ball at `b` after `t` cycles of moving, with `extra` metres
// added to his reach (negative: taken off).
bool can_reach(const RacePlayer& p, const Vec2& b, int t, double extra);
// The same with his drifted start `from` already worked out.
bool can_reach_from(const RacePlayer& p, const Vec2& from, const Vec2& b, int t, double extra);

RaceResult race(const RaceField& field, const Vec2& ball_pos, const Vec2& ball_vel,
                const RaceOptions& opt = {});

// Whether an opponent has a ball at `ball` in his control now: the one who plays a kick made
// this cycle in the race's first step (unless RaceOptions::contest_now).
bool opponent_controls(const RaceField& field, const Vec2& ball);

// Cycles until a ball at `pos` moving with `vel` is first beyond a line of the pitch by more than
// its radius (stepped as the server does); -1 if it stops inside or stays in for `max_cycles`.
int cycles_to_leave(const rcss::ServerParams& sp, const Vec2& pos, const Vec2& vel, int max_cycles = 60);

// Success chance of a ball that a teammate controls `margin` cycles before any opponent (a
// logistic; 0.31 at a tie, 0.69 at one cycle, 0.92 at two).
double margin_probability(double margin);

// The fastest ball one kick sends in global direction `dir`: the kick's acceleration limit
// `accel_max` applied to the ball's current velocity, capped at the ball's top speed.
double one_kick_speed(const rcss::ServerParams& sp, const Vec2& ball_vel, double accel_max, double dir);

}  // namespace parallax::tactics
