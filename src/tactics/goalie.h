// The goalie in play: catch what the rules allow, move onto a shot's path, come out for a ball
// he reaches first, and otherwise guard: near goal the spot with the best worst-case margin
// against shots at the whole goal mouth, farther on the bisector of the angle to the posts
// (goalie_geometry.h). With the ball in his hands: move to the side of the area where a teammate
// is free and throw it to him within the time allowed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rcss/commands.h"
#include "tactics/actions.h"
#include "tactics/goalie_geometry.h"
#include "tactics/situation.h"
#include "world/world_model.h"

namespace parallax::tactics {

// What the goalie remembers between cycles.
struct GoalieMemory {
  long last_catch_attempt = -1000;  // cycles_sensed of the last catch command (the ban starts there)
  long last_move = -1000;           // after a catch: the move to a better spot
  long holding_since = -1;          // cycles_sensed when the current set play with the ball began
  Kicker last_kicker = Kicker::kNone;  // who last had the ball at his feet, as we saw it
  Kicker kicker_before_last = Kicker::kNone;
  GoalieReachTable reach;  // for his player type, built on first use
  double guard_body = 90.0;  // the way he faces across the goal while guarding (+-90)
  long guard_turned = -1000;  // cycles_sensed when he last chose to face the other way
  long last_chase = -1000;   // cycles_sensed of the last cycle he went for the ball
};

// Who of the others last had the ball within kicking distance, from this cycle's picture (kNone
// when nobody is close; never kSelf, which the caller knows from its own kicks): the back-pass
// rule needs to know whether a teammate kicked it to the goalie.
Kicker ball_toucher(const world::WorldModel& wm);

// A player near the ball as the goalie knows him: cycles since seen, and the see's flags.
struct NearBall {
  Vec2 pos = Vec2::Zero();
  int age = 0;
  bool kicking = false, tackling = false;
};
// ball_toucher's rule on plain values: the nearest teammate (seen within 5 cycles) within
// `reach` of the ball, and an opponent (seen within a cycle) within reach + 0.3 and nearer than
// that teammate + 0.3. One of them alone is the toucher. Both at the ball: the teammate when he
// is seen tackling (or kicking) and the ball leaves him (just_kicked_by) while the opponent is not
// seen kicking; the opponent when only he is seen kicking; otherwise kBoth. In 30 matches 16 of
// 22 back passes called on us were our goalie catching a ball our defender had just tackled off
// a HELIOS attacker: both at the ball, it had been kBoth (a legal catch).
Kicker ball_toucher_of(const Vec2& ball, const Vec2& ball_vel, double reach, const std::vector<NearBall>& mates,
                       const std::vector<NearBall>& opps);

// Whether the goalie goes for the ball, `mine` cycles away (by hand: within his catch radius),
// against their `theirs` and our field players' `ours` (-1: never): before our field players
// and, unless already going or by hand, two cycles before them.
bool goalie_goes_first(int mine, int theirs, int ours, bool going, bool by_hand);

// The goalie's own race to a ball on `path` with his catch reach (the intercept table races
// everyone, him too, with the kickable area): the first cycle he can be within the catch radius
// of probability kMinCatchProbability (0.7), when a catch is legal where the ball is then (`cs`
// with the ball there: inside our area, no ban, no back pass); cycles -1 otherwise. A pass across our
// goal mouth 2-3 m in front of him had gone by, to an opponent who shot.
physics::InterceptResult catch_intercept(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                                         const physics::PlayerState& self, const std::vector<Vec2>& path,
                                         const CatchSituation& cs);

// The catch, when the ball is within his catch reach at kMinCatchProbability or more and the rules
// allow it (inside our area, no ban, no back pass); records the attempt in `mem`.
std::optional<rcss::Command> goalie_catch(const world::WorldModel& wm, GoalieMemory& mem,
                                          std::vector<std::string>& events);

// The ball the guard spot plays against (nullopt: the ball as it is): where an opponent gets it
// when they win it, a cycle ahead when one has it now.
std::optional<Vec2> guard_against(const Situation& s, const Vec2& ball, const Vec2& ball_vel);

// The goalie's command in play, and at a restart he does not take: positioning, saves, catches,
// going for a ball he reaches first; never a kick (a ball at his feet is the on-ball search's).
std::optional<rcss::Command> goalie_play_on(const world::WorldModel& wm, const Situation& s,
                                            GoalieMemory& mem, std::vector<std::string>& events);

// Only guarding (also while he may not touch the ball): with the ball within 30 m of our goal, to
// the spot with the best worst-case margin over the goal mouth (minimax_guard), facing across
// the goal the way whose spot is better by a cycle (else the way he faces); farther, on the post
// bisector. `shot_from`: where the ball will be shot from, when not from where it is (the point
// where an opponent gets it).
rcss::Command goalie_guard(const world::WorldModel& wm, GoalieMemory& mem,
                           std::optional<Vec2> shot_from = std::nullopt);

// The goalie with the ball in his hands or at a goal kick (our set play inside our area): his
// move after a catch, fetching the ball, the wait while teammates spread out; nullopt when he
// kicks now, which is the on-ball decision's as every restart kick of ours. His fixed choice
// before (a throw to the teammate with the most room, else 3.0 m a cycle long at the wing) was
// lost at 67 % of goal kicks (s18e and s18g, 20 matches): the long ball was won 14-16 m out.
std::optional<rcss::Command> goalie_with_ball(const world::WorldModel& wm, GoalieMemory& mem,
                                              long mode_start_cycle);

}  // namespace parallax::tactics
