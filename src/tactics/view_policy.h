// The view policy: which view width to use and where to turn the head for the next see, and
// where to put the v18 focus point. Each candidate (width, neck) is scored by the
// decision-weighted squared position error of every object over a short horizon: an object in
// the cone at a see drops to the error of a sighting at its distance, one outside grows. A
// narrow view sees every cycle but a third of the field a wide one does, a wide one every third
// cycle; the horizon's cost weighs the two. The weights (what the decisions need: the ball
// always, the opponents near it, our receivers when we have it) come from the caller.
// Pure functions of value types; see docs/perception.md.
#pragma once

#include <vector>

#include "geom/vec2.h"
#include "rcss/commands.h"

namespace parallax::tactics {

using geom::Vec2;

struct ViewTarget {
  Vec2 pos = Vec2::Zero();  // estimate now, our frame
  Vec2 vel = Vec2::Zero();  // per cycle; the ball's decays by ball_decay, a player's is kept 3 cycles
  double sigma = 1.0;       // 1-sigma position error now (metres)
  double growth = 0.3;      // its growth per cycle unseen
  double weight = 1.0;      // how much the decisions need it
  bool ball = false;
  bool required = false;  // every see keeps it in the cone when some neck can
  // A player may kick it before the see: being within visible_distance now does not mean it is
  // sensed then (a ball kicked away from beside us had been lost for 20 cycles).
  bool contested = false;
};

struct ViewSetup {
  Vec2 self = Vec2::Zero();
  Vec2 self_vel = Vec2::Zero();
  double body_next = 0.0;  // global body direction after this cycle's turn (degrees)
  double neck_min = -90.0, neck_max = 90.0;
  double visible_angle = 90.0;    // the server's base angle: narrow 2/3 of it, normal 4/3, wide 2
  double visible_distance = 3.0;  // nearer objects are sensed whatever the head does
  int cycles_since_see = 0;       // 0: a see arrived this cycle
  rcss::ViewWidth current = rcss::ViewWidth::kNormal;
  int horizon = 6;
  double ball_decay = 0.94;
  double max_sigma = 10.0;  // an error beyond this costs no more
  bool narrow_ok = true, normal_ok = true, wide_ok = true;
};

struct ViewPlan {
  rcss::ViewWidth width = rcss::ViewWidth::kNormal;
  double neck = 0.0;    // relative to body_next, for the next see
  int next_see_in = 1;  // cycles until that see arrives (the neck matters only for it)
  double cost = 0.0;    // the horizon's weighted squared error with this plan
};

// Full and half cone angle of a view width (synchronous see, v18+).
double view_half_angle(rcss::ViewWidth w, double visible_angle = 90.0);
// Whether some neck angle in [neck_min, neck_max] puts the global direction `dir` into the cone
// of width `w` round a body facing `body`, at least `margin` degrees inside its edge.
bool neck_can_hold(double dir, double body, rcss::ViewWidth w, double visible_angle, double neck_min,
                   double neck_max, double margin = 0.0);
// Cycles between sees of a width, and until the next one when the last came `since` cycles ago
// (the server's counter is not reset by a change of width).
int see_interval(rcss::ViewWidth w);
int cycles_to_next_see(rcss::ViewWidth w, int since);

// 1-sigma distance error of a sighting at true distance `d` whose focus point lies `fd` from
// the object (fd = d without a focus): the printed distance averages the log-quantisation errors
// of d and fd (rcssserver VisualSenderPlayer, quantize_step 0.1), each about uniform within
// +-5 %, plus the final 0.1 rounding.
double sighting_sigma(double d, double fd);

// The best plan over the widths allowed.
ViewPlan plan_view(const ViewSetup& setup, const std::vector<ViewTarget>& targets);
// The horizon's cost when the next see comes with this width and neck (later sees of the
// horizon choose their necks greedily), for tests and for plan_view.
double plan_cost(const ViewSetup& setup, const std::vector<ViewTarget>& targets, rcss::ViewWidth width,
                 double first_neck);

// Where the focus point goes for the next see: on the object in the cone (seen from `self` with
// the head at `head` and cone half angle `half`) whose weighted distance error it reduces most,
// or at the observer (fd = d, the default) when no point does better. The focus makes errors of
// objects far from it larger: every object the see reports counts, those in the cone and those
// within visible_distance behind or beside (quantised against the focus as well).
struct FocusChoice {
  double dist = 0.0;  // from the observer, at most 40
  double dir = 0.0;   // relative to the head (the neck after this cycle's turn)
  int target = -1;    // index into the targets, -1 for the observer
};
FocusChoice choose_focus(const Vec2& self, double head, double half, const std::vector<ViewTarget>& targets,
                         double visible_distance = 3.0, double max_focus_dist = 40.0);

}  // namespace parallax::tactics
