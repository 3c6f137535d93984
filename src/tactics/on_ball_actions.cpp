// The on-ball candidates and their evaluation; see on_ball_actions.h.
#include "tactics/on_ball_actions.h"

#include <algorithm>
#include <cmath>

#include "geom/angle.h"
#include "tactics/goalie_geometry.h"

namespace parallax::tactics {

namespace {

const Vec2 kTheirGoal(52.5, 0.0);
constexpr double kLaterKickAccel = 2.3;  // a receiver kicking the ball he has just stopped
constexpr double kSafeMargin = 4.0;      // cycles of margin when no opponent gets there at all
// Margin a kick loses per cycle of the ball's travel to its receiver. Measured (10 matches against
// HELIOS base): kicks the model gave 0.99 or more arrived at 83-86 % as passes to a teammate but
// at 52-72 % as through balls and kicks into space, which travel longer.
constexpr double kMarginLossPerCycle = 0.15;
// A kick is received by a teammate no sooner than its second cycle of travel: in 10 matches 5 %
// of our kicks left the ball with another of ours within 2 m of it, and the race had him
// "receive" a 30 m pass at once (chance 1, worth the ball where it was); 32 of those 87 balls
// went to them.
constexpr int kMateMinStep = 2;
// A receiver who must run for the ball starts a cycle after the kick (he hears of it or sees it
// then): kicks into space raced to a teammate 2 m off the ball's path at 0.99 went past him and
// out (s22a, match 2, cycle 1393: the ball at 2 m a cycle, he a step behind it).
constexpr int kMateReaction = 1;
// A kick of several kicks first moves the ball to a point round us; with our estimates' errors
// that kick let the ball escape in 122 of 555 two-kick passes, clearances and through balls
// (s17d: 1.29 m from us after it, 89 degrees off the aim, a median): the chance it works is
// that much less.
constexpr double kMultiKickEscape = 0.2;
constexpr double kContestedKick = 0.5;  // a kick with an opponent's at the same ball goes our way
constexpr double kDribbleLead = 0.4;     // the dribbled ball ends this far ahead of us
constexpr double kDribbleLineMargin = 2.0;  // a dribble ends at least this far inside the lines
constexpr double kTackleExtra = 0.5;     // a dribble must also stay out of tackle range
constexpr double kHoldCost = 2.0;        // what holding the ball a cycle gives away
// ... and more for every cycle already held: unpressed, holding beat every pass and dribble,
// and our holders stood with the ball for up to 70 cycles (holding was nearly half of our on-ball
// choices, half of those unpressed) while their team closed every lane; then, pressed, held on
// at chance 0 (18 a match, 27 % kept).
constexpr double kHoldCostPerHeldCycle = 1.0;
constexpr double kMaxHoldCost = 15.0;
constexpr double kNoisyGoalHalfWidth = 7.5;  // half the goal's width (7.01) and a ball's noise beyond

bool in_pitch(const Vec2& p, double margin) {
  return std::fabs(p.x()) < 52.5 - margin && std::fabs(p.y()) < 34.0 - margin;
}

// What a lost ball is worth to us: where they get it, or the restart after it went out.
double loss_value(const Vec2& at, bool out) {
  if (out && at.x() > 52.0) return FieldValue::theirs(Vec2(36.0, at.y()));  // their goal kick
  // Over our goal line: between the posts a goal against, else their corner kick.
  if (out && at.x() < -52.0) {
    if (std::fabs(at.y()) < kNoisyGoalHalfWidth) return -FieldValue::kGoal;
    return FieldValue::theirs(Vec2(-52.5, std::copysign(34.0, at.y())));
  }
  return FieldValue::theirs(clamp_to_pitch(at));
}

int later_delay(const HolderState& s) { return s.elapsed > 0 ? 1 : 0; }  // the receiver's trap

}  // namespace

bool heads_into_our_goal(const Vec2& from, const Vec2& vel, double decay) {
  const double speed = vel.norm();
  if (vel.x() >= 0.0 || speed < 1e-9) return false;
  const Vec2 u = vel / speed;
  const double along = (from.x() - kGoalLineX) / -u.x();  // to our goal line
  if (along > speed / (1.0 - decay)) return false;   // it stops short
  return std::fabs(from.y() + u.y() * along) < kNoisyGoalHalfWidth;
}

const char* on_ball_kind_name(OnBallKind k) {
  switch (k) {
    case OnBallKind::kPass: return "pass";
    case OnBallKind::kThrough: return "through";
    case OnBallKind::kSpace: return "space";
    case OnBallKind::kDribble: return "dribble";
    case OnBallKind::kShot: return "shot";
    case OnBallKind::kHold: return "hold";
  }
  return "?";
}

RaceField grown_field(const RaceField& field, int elapsed, double growth, double max_growth) {
  RaceField f = field;
  if (elapsed <= 0) return f;
  for (auto& p : f.players)
    if (!p.teammate) p.uncertainty += std::min(max_growth, growth * elapsed);
  return f;
}

namespace {

// `after_touch`: the race starts a cycle on, with the ball already on its way: nobody can play it
// off the touch in the cycle it is touched (a tackle on a ball the opponent holds).
OnBallAction kick_with(const RaceField& field, const HolderState& state, OnBallKind kind, const Vec2& target,
                       double speed, int kicks, int receiver, bool after_touch = false) {
  OnBallAction a;
  a.kind = kind;
  a.target = target;
  a.receiver = receiver;
  const double dir = geom::dir_deg(target - state.ball);
  a.kicks = kicks;
  a.speed = speed;
  RaceOptions ro;
  ro.delay = a.kicks - 1 + later_delay(state);
  ro.skip = state.holder;
  ro.mate_min_step = kMateMinStep;
  ro.mate_reaction = kMateReaction;
  ro.our_area_closed = state.goal_kick;
  const Vec2 vel = geom::polar(speed, dir);
  if (after_touch) ++ro.delay;
  const Vec2 start = after_touch ? Vec2(state.ball + vel) : state.ball;
  const Vec2 start_vel = after_touch ? Vec2(vel * field.sp->ball_decay) : vel;
  // An opponent with the ball in his control too: both kick this cycle. Raced as if he did not
  // win it at once, and only half of such kicks taken to go our way; the rest lost where it is.
  // Counted as his at once, every kick had chance 0, and a hold at 0.02 beat a clearance: pressed
  // with the ball in our third, holders held 3.3 times a match, losing it there with a goal
  // against following 1.1 times a match (s22a + s22b).
  const bool contested = !after_touch && ro.delay == 0 &&
                         !(ro.our_area_closed && ball_in_our_penalty_area(*field.sp, start)) &&
                         opponent_controls(field, start);
  ro.contest_now = contested;
  const RaceResult r = race(field, start, start_vel, ro);
  const bool out = r.opp < 0 && r.out_cycle >= 0 && (r.mate < 0 || r.out_cycle < r.mate_cycle);
  if (r.mate >= 0) {
    // Followed for ro.follow cycles after the first arrival: an opponent not found by then is
    // at least that much later.
    const double margin = r.opp >= 0 ? r.opp_cycle - r.mate_cycle : std::min<double>(kSafeMargin, ro.follow + 1);
    // The longer the ball travels, the more the opponents' runs differ from the model's: less
    // margin for every cycle it takes.
    a.chance = margin_probability(margin - kMarginLossPerCycle * r.mate_cycle);
    if (kicks > 1) a.chance *= 1.0 - kMultiKickEscape;
    // A ball that leaves the pitch soon after he is to reach it goes out if he is late: the
    // receiver's timing is as uncertain as the opponents'. Without this, kicks into space raced
    // to a teammate at 0.9 or more went out for their kick-in 16 % of the time (s21h, 10
    // matches: 4.8 a match, passes 4.5, dribbles 4.3; 13-17 % of their kick-ins in our half
    // were followed by a goal).
    const int leave = cycles_to_leave(*field.sp, start, start_vel);
    if (leave >= 0) a.chance *= margin_probability(leave + ro.delay - r.mate_cycle);
    a.next_holder = r.mate;
    a.cycles = r.mate_cycle;
    a.end = r.mate_ball;
  } else if (r.opp < 0 && r.out_cycle < 0) {
    a.chance = 0.5;  // nobody gets there within the horizon: a loose ball
    a.end = r.last_ball;
  } else {
    a.chance = 0.0;
    a.end = r.opp >= 0 ? r.opp_ball : r.out_ball;
  }
  a.lost_at = r.opp >= 0 ? r.opp_ball : (r.out_cycle >= 0 ? r.out_ball : a.end);
  a.success_value = FieldValue::ours(a.end) - FieldValue::kPerCycle * a.cycles;
  a.failure_value = loss_value(a.lost_at, out);
  // A ball on its way into our goal that its receiver misses goes in: a tackle deflected at our
  // goalie (judged 0.77 to reach him) rolled past him into the net (s16d, match 6).
  if (heads_into_our_goal(state.ball, vel, field.sp->ball_decay)) a.failure_value = -FieldValue::kGoal;
  if (contested) {
    const double kept = a.chance;
    a.chance = kContestedKick * kept;
    const double lost_here = loss_value(state.ball, false);
    a.failure_value = (kContestedKick * (1.0 - kept) * a.failure_value + (1.0 - kContestedKick) * lost_here) /
                      std::max(1e-9, 1.0 - a.chance);
  }
  a.value = a.chance * a.success_value + (1.0 - a.chance) * a.failure_value;
  return a;
}

}  // namespace

OnBallAction evaluate_kick(const RaceField& field, const HolderState& state, OnBallKind kind,
                           const Vec2& target, double speed, int receiver) {
  const auto& sp = *field.sp;
  const double dir = geom::dir_deg(target - state.ball);
  const double one = one_kick_speed(sp, state.ball_vel, state.kick_accel, dir);
  if (speed <= one + 0.05) return kick_with(field, state, kind, target, speed, 1, receiver);
  // Too fast for one kick: two kicks (a cycle for them to close in), or the fastest single one.
  OnBallAction two = kick_with(field, state, kind, target, std::min(speed, sp.ball_speed_max), 2, receiver);
  if (one < 1.0) return two;
  OnBallAction single = kick_with(field, state, kind, target, one, 1, receiver);
  return single.value > two.value ? single : two;
}

OnBallAction evaluate_touch(const RaceField& field, const HolderState& state, OnBallKind kind, const Vec2& vel,
                            int receiver) {
  const double speed = vel.norm();
  const Vec2 target = state.ball + (speed > 1e-9 ? Vec2(vel / speed) : Vec2(1.0, 0.0));
  return kick_with(field, state, kind, target, speed, 1, receiver, true);
}

OnBallAction evaluate_dribble(const RaceField& field, const HolderState& state, double dir, int dash_cycles) {
  const auto& sp = *field.sp;
  OnBallAction a;
  a.kind = OnBallKind::kDribble;
  a.next_holder = state.holder;
  const RacePlayer& me = field.players[static_cast<std::size_t>(state.holder)];
  const bool aligned = state.body && std::fabs(geom::angle_diff_deg(dir, *state.body)) <= 15.0;
  const int steps = 1 + (aligned ? 0 : 1) + dash_cycles;  // the kick, a turn, the dashes
  const double run = me.run->dist(dash_cycles) + kDribbleLead;
  const double q = sp.ball_decay;
  const double speed = run * (1.0 - q) / (1.0 - std::pow(q, steps));
  a.speed = speed;
  a.end = state.ball + geom::polar(run, dir);
  a.target = a.end;
  a.cycles = steps;
  const double one = one_kick_speed(sp, state.ball_vel, state.kick_accel, dir);
  // Not one kick, or ending near a line (the kick's noise and our trap put 12 % of those ending
  // within 2 m of one out, s21h): not a dribble.
  if (speed > one || !in_pitch(a.end, kDribbleLineMargin)) {
    a.chance = 0.0;
    a.lost_at = state.ball;
    a.failure_value = loss_value(state.ball, false);
    a.value = -1e9;
    return a;
  }
  RaceField f = field;  // opponents may also tackle it
  for (auto& p : f.players)
    if (!p.teammate) p.control += kTackleExtra;
  RaceOptions ro;
  ro.mates = false;
  ro.skip = state.holder;
  ro.delay = later_delay(state);
  ro.horizon = steps + 3;
  const RaceResult r = race(f, state.ball, geom::polar(speed, dir), ro);
  // An opponent who gets to the ball only after we have it again presses the next action, he
  // does not win this one: a cycle's more margin than a race to the same ball (we have it and
  // may kick it first). Before, an opponent 9 m off made every dribble in the open worth less
  // than holding the ball (0.92 at 5 cycles), and holding was our commonest on-ball choice.
  const int gap = r.opp >= 0 ? r.opp_cycle - steps - ro.delay : 0;
  const double margin = r.opp < 0 ? kSafeMargin : gap > 0 ? gap + 1.0 : gap;
  a.chance = margin_probability(margin);
  a.lost_at = r.opp >= 0 ? r.opp_ball : a.end;
  a.success_value = FieldValue::ours(a.end) - FieldValue::kPerCycle * steps;
  a.failure_value = loss_value(a.lost_at, false);
  a.value = a.chance * a.success_value + (1.0 - a.chance) * a.failure_value;
  return a;
}

double shot_chance(const RaceField& field, const Vec2& ball, const Vec2& vel, int delay, int skip, int* goal_cycle) {
  const auto& sp = *field.sp;
  const double q = sp.ball_decay;
  std::vector<Vec2> path{ball};
  std::vector<double> spread{field.ball_error};
  Vec2 b = ball, v = vel;
  double sum = 0.0;
  int cross = -1;
  for (int t = 1; t <= 50 && v.norm() > 0.05; ++t) {
    const Vec2 prev = b;
    b += v;
    v *= q;
    sum = sum * q + 1.0;
    const double s = field.ball_error + field.kick_noise * sum;
    if (b.x() > 52.5) {
      const double a = (52.5 - prev.x()) / std::max(1e-9, b.x() - prev.x());
      const double y = prev.y() + a * (b.y() - prev.y());
      // The noise may carry a ball aimed near a post wide of it.
      if (std::fabs(y) < sp.goal_width * 0.5 - sp.ball_size - 0.5 * s) cross = t;
      break;
    }
    path.push_back(b);
    spread.push_back(s);
  }
  if (goal_cycle) *goal_cycle = cross;
  if (cross < 0) return 0.0;
  double chance = 1.0;
  for (std::size_t i = 0; i < field.players.size(); ++i) {
    if (static_cast<int>(i) == skip) continue;
    const RacePlayer& p = field.players[i];
    if (p.teammate) continue;
    int first = -1;
    for (std::size_t t = 1; t < path.size(); ++t) {
      if (can_reach(p, path[t], static_cast<int>(t) + delay, p.uncertainty + spread[t])) {
        first = static_cast<int>(t);
        break;
      }
    }
    chance *= first < 0 ? margin_probability(kSafeMargin) : margin_probability(first - cross);
  }
  return chance;
}

OnBallAction evaluate_shot(const RaceField& field, const HolderState& state, double goal_y) {
  const auto& sp = *field.sp;
  OnBallAction a;
  a.kind = OnBallKind::kShot;
  a.target = Vec2(52.5, goal_y);
  const double dir = geom::dir_deg(a.target - state.ball);
  const int delay = later_delay(state);
  const double one = one_kick_speed(sp, state.ball_vel, state.kick_accel, dir);
  int cycle = -1;
  a.speed = one;
  a.chance = shot_chance(field, state.ball, geom::polar(one, dir), delay, state.holder, &cycle);
  if (one < sp.ball_speed_max - 0.3) {  // a second kick makes it faster, a cycle later
    int c2 = -1;
    const double two = sp.ball_speed_max - 0.1;
    const double p2 = shot_chance(field, state.ball, geom::polar(two, dir), delay + 1, state.holder, &c2);
    if (p2 > a.chance) {
      a.chance = p2;
      a.speed = two;
      a.kicks = 2;
      cycle = c2;
    }
  }
  a.cycles = std::max(cycle, 0);
  a.end = a.target;
  a.lost_at = Vec2(50.0, goal_y);
  a.success_value = FieldValue::kGoal;
  a.failure_value = loss_value(Vec2(53.0, goal_y), true);
  a.value = a.chance * a.success_value + (1.0 - a.chance) * a.failure_value;
  return a;
}

OnBallAction evaluate_hold(const RaceField& field, const HolderState& state) {
  OnBallAction a;
  a.kind = OnBallKind::kHold;
  a.next_holder = state.holder;
  a.target = a.end = state.ball;
  a.cycles = 1;
  RaceOptions ro;
  ro.mates = false;
  ro.skip = state.holder;
  ro.horizon = 6;
  const RaceResult r = race(field, state.ball, Vec2::Zero(), ro);
  a.chance = margin_probability(r.opp >= 0 ? r.opp_cycle - 2 : kSafeMargin);
  a.lost_at = state.ball;
  // Holding wins nothing while they close in: worth a little less than the ball where it is.
  a.success_value =
      FieldValue::ours(state.ball) - std::min(kMaxHoldCost, kHoldCost + kHoldCostPerHeldCycle * state.held_cycles);
  a.failure_value = loss_value(state.ball, false);
  a.value = a.chance * a.success_value + (1.0 - a.chance) * a.failure_value;
  return a;
}

std::vector<OnBallAction> generate_actions(const RaceField& field_in, const HolderState& state_in,
                                           const ActionOptions& opt) {
  RaceField field = grown_field(field_in, state_in.elapsed, opt.opponent_growth, opt.opponent_growth_max);
  HolderState state = state_in;
  const auto& sp = *field.sp;
  const double q = sp.ball_decay;
  if (state.holder < 0 || state.holder >= static_cast<int>(field.players.size())) return {};
  {
    RacePlayer& h = field.players[static_cast<std::size_t>(state.holder)];
    if (state.elapsed > 0) {  // a later step: he has the ball where the last action left it
      h.pos = state.ball;
      h.vel = Vec2::Zero();
      h.body = state.body;
    }
  }
  for (auto& p : field.players)
    if (p.teammate) p.offside = p.pos.x() > std::max(state.offside_x, state.ball.x());
  if (state.elapsed > 0) state.kick_accel = std::min(state.kick_accel, kLaterKickAccel);

  std::vector<OnBallAction> out;
  out.reserve(200);
  const Vec2 ball = state.ball;
  for (int j = 0; j < static_cast<int>(field.players.size()); ++j) {
    const RacePlayer& m = field.players[static_cast<std::size_t>(j)];
    if (!m.teammate || j == state.holder || m.goalie || m.offside) continue;
    const double d = geom::dist(m.pos, ball);
    if (d < 3.0 || d > 40.0) continue;
    if (opt.passes) {
      for (const double arrive : {0.7, 1.5, 2.3}) {
        const double speed = arrive + d * (1.0 - q);
        if (speed > sp.ball_speed_max + 0.3 && arrive > 0.7) break;
        out.push_back(evaluate_kick(field, state, OnBallKind::kPass, m.pos, std::min(speed, sp.ball_speed_max), j));
      }
      if (opt.lead) {
        const double to_goal = geom::dir_deg(kTheirGoal - m.pos);
        for (const double off : {0.0, 50.0, -50.0}) {
          const Vec2 t = m.pos + geom::polar(4.5, to_goal + off);
          if (!in_pitch(t, 1.5)) continue;
          const double dt = geom::dist(t, ball);
          for (const double arrive : {1.0, 1.8}) {
            const double speed = std::min(sp.ball_speed_max, arrive + dt * (1.0 - q));
            out.push_back(evaluate_kick(field, state, OnBallKind::kPass, t, speed, j));
          }
        }
      }
    }
    if (opt.through && m.pos.x() > ball.x() - 5.0 && m.pos.x() < 42.0) {
      // Behind the defence: well ahead of him, drawn towards the middle.
      const Vec2 t(std::min(m.pos.x() + 11.0, 48.0), m.pos.y() * 0.75);
      const double dt = geom::dist(t, ball);
      for (const double arrive : {0.8, 1.5}) {
        const double speed = std::min(sp.ball_speed_max, arrive + dt * (1.0 - q));
        out.push_back(evaluate_kick(field, state, OnBallKind::kThrough, t, speed, j));
      }
    }
  }
  if (opt.space) {
    const double fwd = geom::dir_deg(kTheirGoal - ball);
    for (const double off : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0}) {
      const double dir = fwd + off;
      const Vec2 t = ball + geom::polar(30.0, dir);
      out.push_back(evaluate_kick(field, state, OnBallKind::kSpace, t, sp.ball_speed_max, -1));
    }
  }
  if (opt.dribbles && state.can_dribble && opt.dribble_dirs > 0) {
    const double to_goal = geom::dir_deg(kTheirGoal - ball);
    for (int k = 0; k < opt.dribble_dirs; ++k) {
      const double dir = to_goal + 360.0 * k / opt.dribble_dirs;
      for (const int n : {4, 8}) {
        OnBallAction a = evaluate_dribble(field, state, dir, n);
        if (a.value > -1e8) out.push_back(a);
      }
    }
    if (state.body) {  // straight ahead needs no turn
      for (const int n : {4, 8}) {
        OnBallAction a = evaluate_dribble(field, state, *state.body, n);
        if (a.value > -1e8) out.push_back(a);
      }
    }
  }
  if (opt.shots && geom::dist(ball, kTheirGoal) < opt.shot_range) {
    for (const double y : {-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0}) out.push_back(evaluate_shot(field, state, y));
  }
  if (opt.hold && state.can_hold) out.push_back(evaluate_hold(field, state));
  return out;
}

}  // namespace parallax::tactics
