// The cycle's situation; see situation.h.
#include "tactics/situation.h"

#include <algorithm>
#include <cmath>

#include "tactics/goalie_geometry.h"
#include "tactics/skill_bridge.h"

namespace parallax::tactics {

namespace {
const Vec2 kOurGoal(-52.5, 0.0);
constexpr int kGoalieUnum = 1;
constexpr double kPressDistance = 1.0;  // the presser stands this far from the ball, goal-side
constexpr double kCoverDistance = 6.0;  // the cover this far behind it
constexpr int kMaxMarkAge = 30;
// With the ball behind this x the forwards mark too.
constexpr double kForwardsMarkX = -15.0;
// Cycles of lookahead last cycle's presser and cover are given to keep their tasks.
constexpr int kPressKeepCycles = 2;
constexpr double kDribbleSpeed = 0.7;   // m per cycle of an opponent dribbling at our goal
// The fastest dribble we plan for: a dribbler's own speed is near his top (1.0-1.2 m a cycle)
// in the cycles he dashes, but the kicks in between cost him; HELIOS's wingers make 0.8-0.9 m a
// cycle along the line. Planned at 1.0, nobody of ours (1.0 m a cycle here) ever got in front.
constexpr double kMaxDribbleSpeed = 0.9;
constexpr double kRunSpeed = 1.0;       // m per cycle of ours running
constexpr int kMaxPressLookahead = 30;
// A holder moving this fast (m a cycle) dribbles where he is going, not at our goal.
constexpr double kMovingHolder = 0.3;
constexpr double kMaxRunAhead = 20.0;  // metres of such a run we look ahead
// Meeting a moving holder on his run counts as this many cycles later than standing goal-side of
// him then: the block is preferred, the meeting taken when it comes much sooner.
constexpr int kMeetPenalty = 3;
constexpr double kGoalLine = 52.5, kTouchLine = 34.0;
// A defender whose formation place with the ball on the centre spot is this close to the middle
// is a centre back.
constexpr double kCentreBackLane = 10.0;
// far_side_of: the ball beyond these (our third, out wide).
constexpr double kFarSideX = -30.0, kFarSideY = 8.0;
// The defensive line stays in front of our goal area (x = -47), except with the ball beyond
// these, out wide by our goal line: then it may stand on the goal area's front.
constexpr double kDeepestLine = -45.5, kByLineDeepestLine = -49.0;
constexpr double kByLineBallX = -44.0, kByLineBallY = 7.0;
}  // namespace

double defence_line(const Vec2& ball, double deepest_runner_x, double formation_line_x) {
  // The gap to the ball shrinks from 8 m far up the pitch to 3 m at our box: close to our goal
  // there is no room to leave behind the line.
  const double gap = std::clamp(3.0 + (ball.x() + 36.0) * 0.1, 3.0, 8.0);
  double line = std::min(formation_line_x, ball.x() - gap);
  line = std::min(line, deepest_runner_x - 1.0);
  // Out of the goal area, except with the ball out wide by our goal line: its pull-back then
  // goes across the goal area's front, where we had nobody (0.04 field players at those moments)
  // and 10 of the 11 received there were scored (s24i, s24j, s25a: 30 matches).
  const bool by_our_goal_line = ball.x() < kByLineBallX && std::fabs(ball.y()) > kByLineBallY;
  const double deepest = by_our_goal_line ? kByLineDeepestLine : kDeepestLine;
  return std::clamp(line, deepest, 0.0);
}

int press_lookahead(const Vec2& from, const Vec2& holder, int their_cycles, Vec2* spot, const Vec2& run) {
  const Vec2 run_to = posts_bisector_point(holder);
  Vec2 dir = (run_to - holder).norm() > 0.1 ? Vec2((run_to - holder).normalized()) : Vec2(-1.0, 0.0);
  double run_len = std::max(0.0, geom::dist(holder, run_to) - 6.0);
  double speed = kDribbleSpeed;
  if (run.norm() >= kMovingHolder) {
    dir = run.normalized();
    // At his own pace: HELIOS's wingers dribble at 0.8-0.9 m a cycle, and a presser planned
    // for 0.7 ran beside the dribbler down the touch line without ever getting in front.
    speed = std::clamp(run.norm(), kDribbleSpeed, kMaxDribbleSpeed);
    run_len = kMaxRunAhead;
    // Not beyond the touch lines or our goal line.
    if (dir.x() < -1e-9) run_len = std::min(run_len, (holder.x() + kGoalLine) / -dir.x());
    if (dir.y() < -1e-9) run_len = std::min(run_len, (holder.y() + kTouchLine) / -dir.y());
    if (dir.y() > 1e-9) run_len = std::min(run_len, (kTouchLine - holder.y()) / dir.y());
    run_len = std::max(0.0, run_len);
  }
  // One cycle to turn, then about a metre a cycle.
  auto in_time = [&](const Vec2& q, int k) { return geom::dist(from, q) / kRunSpeed + 1.0 <= their_cycles + k; };
  Vec2 p = holder;
  int k = 0;
  for (; k <= kMaxPressLookahead; ++k) {
    p = blocking_point(holder + dir * std::min(run_len, speed * k), kOurGoal, kPressDistance);
    if (in_time(p, k)) break;
  }
  if (run.norm() >= kMovingHolder) {
    // A moving holder may also be met on his run, at the ball: a player level with a winger
    // racing down the touch line cannot get a step goal-side of him in time, but can close him
    // down from the side. Without this a presser 15 m behind kept the task (nobody got in front
    // within the lookahead: a tie) while a back level with the winger, 4 m inside, ran beside
    // him as the cover from the halfway line to our byline (s21h, match 1, cycles 389-447).
    for (int m = 0; m + kMeetPenalty < k && m <= kMaxPressLookahead; ++m) {
      const Vec2 q = holder + dir * std::min(run_len, speed * m);
      if (in_time(q, m)) {
        k = m + kMeetPenalty;
        p = q;
        break;
      }
    }
  }
  if (k > kMaxPressLookahead) {
    // Nobody of this lookahead gets there: the nearer to the holder ranks first. As a tie, last
    // cycle's presser had kept the task from 15 m behind the winger.
    k = kMaxPressLookahead + 1 + static_cast<int>(geom::dist(from, holder));
  }
  if (spot) *spot = p;
  return k;
}

bool wide_near_goal(const Vec2& p) { return p.x() < -32.5 && std::fabs(p.y()) > 12.0; }

int far_side_of(const Vec2& ball) {
  if (ball.x() >= kFarSideX || std::fabs(ball.y()) <= kFarSideY) return 0;
  return ball.y() > 0.0 ? -1 : 1;
}

PressPlan plan_press(const std::vector<std::pair<int, Vec2>>& ours, const Vec2& holder, int their_cycles,
                     const PressPlan& previous, const Vec2& run, const std::vector<int>& box_keepers) {
  const bool keep_box = wide_near_goal(holder);
  auto kept_in_box = [&](int unum) {
    return keep_box && std::find(box_keepers.begin(), box_keepers.end(), unum) != box_keepers.end();
  };
  struct Cand {
    int k, unum;
    Vec2 spot;
  };
  std::vector<Cand> c;
  for (const auto& [unum, pos] : ours) {
    Cand x{0, unum, holder};
    x.k = press_lookahead(pos, holder, their_cycles, &x.spot, run);
    c.push_back(x);
  }
  // Each task goes to the fastest, last cycle's holder of the task ranking as if a little faster.
  auto pick = [&](int keep, int except) {
    const Cand* best = nullptr;
    int best_rank = 0;
    for (const bool box_keepers_too : {false, true}) {
      for (const Cand& x : c) {
        if (x.unum == except || kept_in_box(x.unum) != box_keepers_too) continue;
        const int rank = x.k - (x.unum != 0 && x.unum == keep ? kPressKeepCycles : 0);
        if (!best || rank < best_rank || (rank == best_rank && x.unum < best->unum)) best = &x, best_rank = rank;
      }
      if (best) break;
    }
    return best;
  };
  PressPlan plan;
  if (const Cand* p = pick(previous.presser, -1)) {
    plan.presser = p->unum;
    plan.press_cycles = p->k;
    plan.press_point = p->spot;
    plan.cover_point = blocking_point(plan.press_point, kOurGoal, kCoverDistance - kPressDistance);
    if (const Cand* q = pick(previous.cover, p->unum)) plan.cover = q->unum;
  }
  return plan;
}

bool is_far_keeper(const Situation& s, int unum) {
  return std::find(s.far_keepers.begin(), s.far_keepers.end(), unum) != s.far_keepers.end();
}

const Assignment* my_mark(const Situation& s, int unum) {
  for (const auto& a : s.marks)
    if (a.marker_unum == unum) return &a;
  return nullptr;
}

Situation build_situation(const world::WorldModel& wm, const FormationSet& formations, const Situation* previous) {
  const auto& g = wm.game();
  Situation s;
  s.rows = intercept_players(wm);
  // Only the fastest opponent's race matters to the decision (every teammate's is used).
  physics::InterceptOptions io;
  io.fastest_opponent_only = true;
  s.table.update(g.server(), physics::BallState{wm.ball().pos, wm.ball().vel}, s.rows, io);
  const auto& res = s.table.results();
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const auto& r = s.rows[i];
    if (!r.teammate || r.unum == kGoalieUnum) continue;
    if (res[i].cycles >= 0 && (s.our_cycles < 0 || res[i].cycles < s.our_cycles)) s.our_cycles = res[i].cycles;
  }
  s.their_cycles = s.table.opponent_cycles();
  // A tie (one of ours and one of theirs both at the ball, or arriving together) is theirs: our
  // fastest goes for the ball anyway, and the others defend. Given to us, it had sent the rest
  // of the team to their support spots whenever our presser reached a holder at our byline
  // (s1, match 1, cycle 566: four of seven such pictures had "we win", and their forward scored
  // unmarked from the cross).
  s.they_win_ball = s.their_cycles >= 0 && (s.our_cycles < 0 || s.their_cycles <= s.our_cycles);

  const Vec2 ball = wm.ball().pos;
  // A player's side of the pitch: his place with the ball on the centre spot.
  auto centre_place_y = [&](int unum) { return formations.get(Shape::kNormal).position(unum, Vec2::Zero()).y(); };
  s.far_side = far_side_of(ball);
  if (s.far_side != 0)
    for (int u = 2; u <= 11; ++u)
      if (formations.role(u) == Role::kDefender && centre_place_y(u) * s.far_side > 0.0) s.far_keepers.push_back(u);
  s.shape = shape_for(g.play_mode(), g.side(), ball, s.our_cycles, s.their_cycles);
  const Formation& formation = formations.get(s.shape);
  // Our positions as we know them (ourselves exactly, teammates from the world model, the long
  // unseen at their formation spot), so that every teammate reasons from nearly the same picture.
  std::vector<std::pair<int, Vec2>> field_players;
  std::vector<Vec2> all_ours;
  auto pos_of = [&](int unum) -> Vec2 {
    if (unum == g.unum()) return wm.self().pos;
    for (const auto& t : wm.teammates())
      if (t.unum == unum && t.age <= 10) return t.pos;
    return formation.position(unum, ball);
  };
  for (int u = 1; u <= 11; ++u) {
    const Vec2 p = pos_of(u);
    all_ours.push_back(p);
    if (u != kGoalieUnum) field_players.push_back({u, p});
  }

  if (s.they_win_ball && s.table.fastest_opponent() >= 0) {
    const auto& row = s.rows[static_cast<std::size_t>(s.table.fastest_opponent())];
    const Vec2 at = res[static_cast<std::size_t>(s.table.fastest_opponent())].ball_pos;
    s.holder = at;
    double best = 1e18;
    for (std::size_t i = 0; i < wm.opponents().size(); ++i) {
      const double d = geom::dist(wm.opponents()[i].pos, row.state.pos);
      if (d < best) {
        best = d;
        s.holder_index = static_cast<int>(i);
      }
    }
    PressPlan before;
    if (previous) before.presser = previous->presser, before.cover = previous->cover;
    Vec2 run = Vec2::Zero();  // the holder's own motion, when we have seen it lately
    if (s.holder_index >= 0) {
      const auto& h = wm.opponents()[static_cast<std::size_t>(s.holder_index)];
      // His velocity as the server prints it, after the step's decay (0.35 for a winger making
      // 0.9 m a cycle), not his pace: planned at his pace (the velocity over the decay), goals
      // against did not fall (s25h: 5.9 a match, 10 matches).
      if (h.age <= 3) run = h.vel;
    }
    // The centre backs: defenders whose place with the ball on the centre spot is central.
    // Needed only against a holder out wide near our goal: no formation lookups otherwise.
    std::vector<int> box_keepers;
    if (wide_near_goal(at))
      for (int u = 2; u <= 11; ++u)
        if (formations.role(u) == Role::kDefender &&
            (is_far_keeper(s, u) || std::fabs(centre_place_y(u)) < kCentreBackLane))
          box_keepers.push_back(u);
    const PressPlan plan = plan_press(field_players, at, s.their_cycles, before, run, box_keepers);
    s.presser = plan.presser;
    s.press_cycles = plan.press_cycles;
    s.press_point = plan.press_point;
    s.cover = plan.cover;
    s.cover_point = plan.cover_point;
  }

  // Marking: defenders and midfielders who neither press nor cover; with the ball in our part of
  // the pitch the forwards too (they take the opponents near their zone, so the defenders are
  // not drawn out of the box).
  std::vector<Marker> markers;
  std::vector<Vec2> others;
  const bool forwards_mark = ball.x() < kForwardsMarkX;
  for (int u = 1; u <= 11; ++u) {
    const Role role = formations.role(u);
    const bool marks = (role == Role::kDefender || role == Role::kMidfielder || (forwards_mark && role == Role::kForward)) &&
                       u != s.presser && u != s.cover;
    if (marks)
      markers.push_back({u, all_ours[static_cast<std::size_t>(u - 1)], formation.position(u, ball),
                         is_far_keeper(s, u) ? s.far_side : 0});
    else
      others.push_back(all_ours[static_cast<std::size_t>(u - 1)]);
  }
  std::vector<MarkOpponent> opps;
  for (const auto& o : wm.opponents()) {
    MarkOpponent m;
    m.pos = o.pos;
    m.vel = o.vel;
    m.pos_sigma = o.pos_sigma;
    m.age = o.age;
    m.unum = o.unum;
    m.goalie = o.goalie;
    opps.push_back(m);
  }
  MarkingOptions mo;
  mo.max_age = kMaxMarkAge;
  s.marks = assign_marks(markers, opps, ball, s.holder_index, others, mo,
                         previous ? previous->marks : std::vector<Assignment>{});

  // The defensive line: the back four's formation line, the ball, and attackers running behind.
  double formation_line = 0.0;
  int defenders = 0;
  for (int u = 2; u <= 11; ++u)
    if (formations.role(u) == Role::kDefender) {
      formation_line += formation.position(u, ball).x();
      ++defenders;
    }
  formation_line = defenders > 0 ? formation_line / defenders : -30.0;
  double runner = 52.5;
  for (const auto& o : wm.opponents()) {
    if (o.age > 10 || o.goalie) continue;
    // Running at our goal within a few metres of the line: he would be onside behind it. With
    // the ball theirs in our half, nobody is left behind the line at all (no offside trap:
    // their forwards had been receiving in our box behind defenders standing 5-10 m upfield).
    const bool running = o.vel.x() < -0.3 && o.pos.x() < formation_line + 6.0;
    const bool behind = s.they_win_ball && ball.x() < 0.0 && o.pos.x() < formation_line;
    if (running || behind) runner = std::min(runner, o.pos.x());
  }
  s.defence_line_x = defence_line(ball, runner, formation_line);

  std::vector<double> xs;
  for (const auto& o : wm.opponents())
    if (o.age < 20) xs.push_back(o.pos.x());
  s.offside_line_x = offside_line(ball.x(), std::move(xs));
  return s;
}

double offside_line(double ball_x, std::vector<double> opponent_xs) {
  std::sort(opponent_xs.rbegin(), opponent_xs.rend());
  // With fewer than two known, the second-last is unknown: the half-way line is the safe guess.
  const double second_last = opponent_xs.size() >= 2 ? opponent_xs[1] : 0.0;
  return std::max({ball_x, second_last, 0.0});
}

}  // namespace parallax::tactics
