// The goalie; see goalie.h.
#include "tactics/goalie.h"

#include <algorithm>
#include <cmath>

#include "skills/context.h"
#include "skills/intercept.h"
#include "skills/movement.h"
#include "tactics/actions.h"
#include "tactics/skill_bridge.h"
#include "tactics/view_policy.h"

namespace parallax::tactics {

namespace cmd = rcss::cmd;
using rcss::PlayModeKind;

namespace {
// A catch is tried from this server probability up (a failed try starts the ban all the same).
constexpr double kMinCatchProbability = 0.7;
// Wait this long with the ball in hand so teammates spread out (the set play times out at 100).
constexpr int kHoldCycles = 20;
// Ball within this distance of our goal: the goalie moves at full effort.
constexpr double kUrgentDistance = 35.0;
// How far out the goalie stands at most: deeper positions leave him too little time for a shot
// to the far post (HELIOS base keeps x = -49.8, 2.7 m out).
constexpr double kMaxGuardDepth = 3.0;
// Body within this of the goal line's direction: the guard steps by omni-dash up to kOmniRange.
constexpr double kAcrossTolerance = 25.0;
constexpr double kOmniRange = 8.0;
// The catch radius the guard spot plans with: catch_radius (1.3 m for the default type) less a
// margin for noise.
constexpr double kGuardReach = 1.1;
// The guard faces the other way across the goal when its spot's margin is better by this, and
// not again within kTurnRoundHold cycles (the two ways' margins swap back and forth as the ball
// rolls, and he had turned round four times in ten cycles).
constexpr double kTurnRoundGain = 1.0;
constexpr long kTurnRoundHold = 20;
// The guard faces the way from which his narrow view can hold the ball with the neck, this far
// inside the cone's edge (the ball moves): 110 degrees from his body with the default
// parameters. Facing across the goal the other way from the ball, he could not see it (a match:
// the ball rolled across in front of him at 127 degrees from his body, unseen for 6 cycles, and
// was shot past him).
constexpr double kGuardSeesBallMargin = 10.0;
// On a shot's path within this: he stays where he is.
constexpr double kOnPathTolerance = 0.2;

// Moves the goalie to `target` keeping his body across the goal (facing +-90 degrees), so that a
// sideways step along the line is a plain forward or backward dash with no turn first: a shot
// leaves him no time to turn (HELIOS base's goalie does the same). Far moves turn as usual.
// `facing`: +90 or -90 to face that way across the goal; 0 for whichever is nearer his body.
rcss::Command goalie_move(const world::WorldModel& wm, const Vec2& target, double tol, double power,
                          double facing = 0.0) {
  const auto& g = wm.game();
  const auto& self = wm.self();
  const physics::PlayerState s = self_state(wm);
  const Vec2 next = self.pos + self.vel;
  const double want = facing != 0.0 ? facing
                      : std::fabs(geom::angle_diff_deg(self.body, 90.0)) <= 90.0 ? 90.0
                                                                                 : -90.0;
  const double across = std::fabs(geom::angle_diff_deg(self.body, want));
  // Told to face the other way (facing this way he cannot see the ball): he turns round first.
  // Moving on as he faced, he had gone 3 to 6 cycles without seeing a ball dribbled across in
  // front of our goal, and was beaten by the shot that followed (s18, 2 goals in one match).
  const auto face_want = [&] { return face(wm, self.pos + geom::polar(10.0, want)); };
  if (facing != 0.0 && across > 90.0) return face_want();
  if (geom::dist(next, target) <= tol) {
    if (across > 12.0) return face_want();
    if (auto c = skills::stop(make_skill_context(wm))) return *c;
    return cmd::turn(0);
  }
  physics::ReachOptions ro;
  ro.tolerance = tol;
  ro.max_power = power;
  // With his body along the goal line he steps without turning (v18 dash direction): a turn
  // costs the cycle, and the guard spot moves with the ball every cycle (turn, dash, turn, ...
  // left him at a third of his speed when a shot came).
  const auto mode = across <= kAcrossTolerance && geom::dist(self.pos, target) < kOmniRange ? physics::ReachMode::kOmniDash
                                                                                            : physics::ReachMode::kAuto;
  const auto c = physics::reach_command(g.server(), g.self_type(), s, target, mode, ro);
  if (c.action == physics::BodyAction::kNone) return face(wm, wm.ball().pos);
  return skills::to_command(c);
}

}  // namespace

Kicker ball_toucher_of(const Vec2& ball, const Vec2& ball_vel, double reach, const std::vector<NearBall>& mates,
                       const std::vector<NearBall>& opps) {
  // Teammates known up to 5 cycles ago (back passes from teammates he had not looked at for a
  // few cycles were caught in measured matches): better a catch missed than a back pass, which
  // gives them an indirect free kick in our area.
  const NearBall* mate = nullptr;
  double best = reach;
  for (const auto& t : mates)
    if (t.age <= 5 && geom::dist(t.pos, ball) < best) {
      best = geom::dist(t.pos, ball);
      mate = &t;
    }
  const NearBall* opp = nullptr;
  for (const auto& o : opps)
    if (o.age <= 1 && geom::dist(o.pos, ball) < best + 0.3) {  // an opponent close too: his
      best = geom::dist(o.pos, ball);                           // touch makes a catch legal
      opp = &o;
    }
  if (!opp) return mate ? Kicker::kTeammate : Kicker::kNone;
  if (!mate) return Kicker::kOpponent;
  // Both at the ball. The server forgets both kickers only when both touch it in the same cycle
  // (CatchRef: its touched flags are cleared every cycle); a back pass was called in a match
  // when the goalie, taking it for the opponent's touch, kicked the ball and then caught it.
  const bool mate_touched = (mate->tackling || mate->kicking) && just_kicked_by(mate->pos, ball, ball_vel);
  const bool opp_kicked = opp->kicking && opp->age == 0;
  if (mate_touched && !opp_kicked) return Kicker::kTeammate;
  if (opp_kicked && !mate_touched) return Kicker::kOpponent;
  return Kicker::kBoth;
}

Kicker ball_toucher(const world::WorldModel& wm) {
  const auto& g = wm.game();
  // Ourselves we know from our own commands (the caller records our kicks), not from being near.
  auto near = [](const world::PlayerState& p) { return NearBall{p.pos, p.age, p.kicking, p.tackling}; };
  std::vector<NearBall> mates, opps;
  for (const auto& t : wm.teammates()) mates.push_back(near(t));
  for (const auto& o : wm.opponents()) opps.push_back(near(o));
  return ball_toucher_of(wm.ball().pos, wm.ball().vel, g.self_type().kickable_area(g.server()) + 0.2, mates, opps);
}

std::optional<rcss::Command> goalie_with_ball(const world::WorldModel& wm, GoalieMemory& mem,
                                              long mode_start_cycle) {
  const auto& g = wm.game();
  const Vec2 ball = wm.ball().pos;
  const long now = g.cycles_sensed();
  const long waited = now - mode_start_cycle;
  const bool caught = g.play_mode().kind == PlayModeKind::kFreeKick ||
                      g.play_mode().kind == PlayModeKind::kGoalieCatchBall;
  // Until that move, no turn: the held ball turns with his body, and a catch on the area's
  // edge turned the ball out of the area (a catch fault in a measured match).
  if (caught && waited < 2 && mem.last_move < mode_start_cycle) return cmd::turn(0.0);
  // After a catch: one move to the side of the area with more room (the ball moves with him).
  if (caught && waited >= 2 && mem.last_move < mode_start_cycle) {
    double room_pos = 0.0, room_neg = 0.0;
    for (const auto& o : wm.opponents()) {
      if (o.age > 20) continue;
      const double d = o.pos.y() >= 0 ? 1.0 : -1.0;
      (d > 0 ? room_pos : room_neg) += 1.0 / std::max(3.0, geom::dist(o.pos, Vec2(-40.0, 12.0 * d)));
    }
    const double side = room_pos <= room_neg ? 1.0 : -1.0;
    mem.last_move = now;
    return cmd::move(-40.0, 12.0 * side);
  }
  if (!wm.ball_kickable()) {
    if (auto c = go_to(wm, ball, 0.7, 100.0)) return c;
    return face(wm, Vec2(0, 0));
  }
  if (waited < kHoldCycles) return face(wm, Vec2(0, 0));
  return std::nullopt;  // the kick: the on-ball decision's
}

bool goalie_goes_first(int mine, int theirs, int ours, bool going, bool by_hand) {
  if (mine < 0 || (ours >= 0 && mine > ours)) return false;
  // A lead of two cycles on them before he leaves his spot, except once going and by hand: a
  // pass across our goal mouth went 2-3 m in front of him to a tap-in at the far post while he
  // waited for that lead (s18a: 16 of 87 goals came after such passes).
  const int lead = going || by_hand ? 0 : 2;
  return theirs < 0 || mine + lead <= theirs;
}

physics::InterceptResult catch_intercept(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                                         const physics::PlayerState& self, const std::vector<Vec2>& path,
                                         const CatchSituation& cs) {
  physics::InterceptResult none;
  const double radius = catch_radius(sp, type, kMinCatchProbability);
  if (radius <= 0.0) return none;
  // The race ends at a point of the path, and a catch is legal only inside the area: a path
  // that never enters it needs no race (most cycles, with the ball upfield).
  if (std::none_of(path.begin(), path.end(), [&](const Vec2& p) { return ball_in_our_penalty_area(sp, p, 0.3); }))
    return none;
  physics::InterceptOptions opt;
  opt.control_buffer = 0.0;
  const physics::InterceptResult r = physics::intercept(sp, type, self, path, opt, radius);
  if (r.cycles < 0) return none;
  // Within the radius now: his catch must reach it as he stands (the catch direction is within
  // +-90 degrees of his body; a ball 0.8 m behind his back is not his by hand).
  if (r.cycles == 0 && catch_probability(sp, type, self.pos, self.body, r.ball_pos) < kMinCatchProbability) return none;
  CatchSituation at = cs;
  at.ball = r.ball_pos;
  return catch_allowed(sp, at, 0.3) ? r : none;
}

namespace {

CatchSituation catch_situation(const world::WorldModel& wm, const GoalieMemory& mem) {
  const auto& g = wm.game();
  CatchSituation cs;
  cs.play_on = g.play_mode().kind == PlayModeKind::kPlayOn;
  cs.ball = wm.ball().pos;
  cs.cycles_since_catch = static_cast<int>(std::min<long>(g.cycles_sensed() - mem.last_catch_attempt, 1000));
  cs.last_kicker = mem.last_kicker;
  cs.kicker_before_last = mem.kicker_before_last;
  return cs;
}

}  // namespace

namespace {

// goalie_catch with the rules' answer (catch_allowed) already known.
std::optional<rcss::Command> catch_if_sure(const world::WorldModel& wm, GoalieMemory& mem, bool allowed,
                                           std::vector<std::string>& events) {
  const auto& g = wm.game();
  if (!allowed || wm.ball().age > 1) return std::nullopt;
  const CatchChance c = best_catch(g.server(), g.self_type(), wm.self().pos, wm.self().body, wm.ball().pos);
  if (c.probability < kMinCatchProbability) return std::nullopt;
  mem.last_catch_attempt = g.cycles_sensed();
  events.push_back("catch time " + std::to_string(g.time()));
  return cmd::catch_ball(c.dir);
}

}  // namespace

std::optional<rcss::Command> goalie_catch(const world::WorldModel& wm, GoalieMemory& mem,
                                          std::vector<std::string>& events) {
  return catch_if_sure(wm, mem, catch_allowed(wm.game().server(), catch_situation(wm, mem), 0.3), events);
}

std::optional<rcss::Command> goalie_play_on(const world::WorldModel& wm, const Situation& s,
                                            GoalieMemory& mem, std::vector<std::string>& events) {
  const auto& g = wm.game();
  const auto& sp = g.server();
  const auto& type = g.self_type();
  const auto& self = wm.self();
  const Vec2 ball = wm.ball().pos;
  const long now = g.cycles_sensed();

  const CatchSituation cs = catch_situation(wm, mem);
  const bool may_catch = catch_allowed(sp, cs, 0.3);
  if (auto c = catch_if_sure(wm, mem, may_catch, events)) return c;
  // No kick here: a ball at his feet in play, or at his restart, is the on-ball search's
  // (TeamDecision::goalie_play); in any other mode the kick is not his (their restart, or ours
  // outside our area, which a field player takes).
  // A shot on its way: onto its path, as early as the reach model allows.
  if (wm.ball().age <= 2 && wm.ball().vel_age <= 3) {
    if (const auto shot = predict_shot(sp, ball, wm.ball().vel)) {
      SaveOptions so;
      so.may_catch = may_catch || catch_allowed(sp, CatchSituation{cs.play_on, shot->point, cs.cycles_since_catch,
                                                                   cs.last_kicker, Kicker::kNone}, 0.3);
      const auto save = plan_save(sp, type, self_state(wm), *shot, so);
      if (save && save->first.action != physics::BodyAction::kNone) {
        events.push_back("save time " + std::to_string(g.time()) + " in " + std::to_string(save->cycle));
        return skills::to_command(save->first);
      }
      if (!save) {
        // Out of reach by the model: still the best bet is the point of the path nearest to us.
        Vec2 target = shot->point;
        double best = 1e9;
        for (const auto& p : shot->path) {
          const double d = geom::dist(p, self.pos);
          if (d < best) {
            best = d;
            target = p;
          }
        }
        target.x() = std::max(target.x(), -52.3);
        return goalie_move(wm, target, 0.3, 100.0);
      }
      if (save) {
        // Already on the path by the plan: stay on it without turning (a turn to face the ball
        // cost the last two cycles of a shot that passed 1.4 m from him): a small omni-dash to
        // the path's point nearest to him, which also takes up the estimate's drift.
        Vec2 target = save->target;
        for (std::size_t i = 1; i < shot->path.size(); ++i) {
          const Vec2 q = geom::closest_on_segment(self.pos, shot->path[i - 1], shot->path[i]);
          if (geom::dist(q, self.pos) < geom::dist(target, self.pos)) target = q;
        }
        physics::ReachOptions ro;
        ro.tolerance = kOnPathTolerance;
        const auto c = physics::reach_command(sp, type, self_state(wm), target, physics::ReachMode::kOmniDash, ro);
        if (c.action != physics::BodyAction::kNone) return skills::to_command(c);
        if (auto stop = skills::stop(make_skill_context(wm))) return *stop;
        return cmd::turn(0);
      }
    }
  }
  // A ball he reaches first, in or just outside the area: go and get it.
  const int self_row = s.table.self_index();
  if (cs.play_on && self_row >= 0) {
    const auto& mine = s.table.results()[static_cast<std::size_t>(self_row)];
    // Once going he keeps on while no opponent is sooner (a chase dropped and taken up again
    // every other cycle left him turning between the ball and his spot).
    const bool going = mem.last_chase == now - 1;
    // With his hands he reaches farther: a ball crossing the area within his catch radius.
    const physics::InterceptResult hands = catch_intercept(sp, type, self_state(wm), s.table.path(), cs);
    const bool by_hand = hands.cycles >= 0 && (mine.cycles < 0 || hands.cycles < mine.cycles);
    const int my_cycles = by_hand ? hands.cycles : mine.cycles;
    const bool first = goalie_goes_first(my_cycles, s.their_cycles, s.our_cycles, going, by_hand);
    const Vec2 at = by_hand ? hands.ball_pos : mine.ball_pos;
    if (first && by_hand) {
      if (!going)
        events.push_back("chase time " + std::to_string(g.time()) + " by hand " + std::to_string(my_cycles) +
                         " theirs " + std::to_string(s.their_cycles) + " ours " + std::to_string(s.our_cycles));
      mem.last_chase = now;
      // The race's own first step (it plans to be within the catch radius at `at`).
      if (hands.first.action != physics::BodyAction::kNone) return skills::to_command(hands.first);
      return goalie_move(wm, at, 0.3, 100.0);
    }
    if (first && at.x() < -34.0 && std::fabs(at.y()) < 22.0) {
      if (auto c = skills::intercept(make_skill_context(wm))) {
        if (!going)
          events.push_back("chase time " + std::to_string(g.time()) + " mine " + std::to_string(mine.cycles) +
                           " theirs " + std::to_string(s.their_cycles) + " ours " + std::to_string(s.our_cycles));
        mem.last_chase = now;
        return c;
      }
    }
  }
  return goalie_guard(wm, mem, guard_against(s, wm.ball().pos, wm.ball().vel));
}

std::optional<Vec2> guard_against(const Situation& s, const Vec2& ball, const Vec2& ball_vel) {
  if (!s.they_win_ball || !s.holder) return std::nullopt;
  // An opponent at the ball shoots from where it rolls to next: against where it is now, the
  // goalie's spot lagged a dribbler by about a metre when the shot came (s18b: 1.0-1.2 m from
  // the minimax spot of the ball at the kick, worth 1.0-1.4 cycles of margin).
  if (s.their_cycles == 0) return ball + ball_vel;
  return s.holder;  // a pass's receiver shoots first time
}

rcss::Command goalie_guard(const world::WorldModel& wm, GoalieMemory& mem, std::optional<Vec2> shot_from) {
  const auto& g = wm.game();
  const Vec2 ball = shot_from.value_or(wm.ball().pos);
  const double to_goal = geom::dist(ball, Vec2(kGoalLineX, 0.0));
  const bool urgent = to_goal < kUrgentDistance;
  const double power = dash_power(wm, urgent ? 100.0 : 60.0, urgent);
  if (to_goal > MinimaxGuardOptions{}.max_ball_dist) {
    GuardOptions go;
    go.max_depth = kMaxGuardDepth;
    return goalie_move(wm, goalie_guard_point(ball, go), urgent ? 0.4 : 1.0, power);
  }
  if (mem.reach.empty() || mem.reach.type_id() != g.self_type().id)
    mem.reach = GoalieReachTable(g.server(), g.self_type(), kGuardReach);
  // Near enough to shoot: the spot with the best worst-case margin over the goal mouth, for
  // either way he may face; he turns round only for a clear gain (a turn costs a cycle).
  const long now = g.cycles_sensed();
  const MinimaxGuardOptions band = guard_band(ball);
  const GuardSpot keep = minimax_guard(ball, mem.guard_body, mem.reach, band);
  // He faces the way from which he can see the ball; otherwise the other way is weighed every
  // 4th cycle (the search costs about 0.3 ms a way).
  const double ball_dir = geom::dir_deg(wm.ball().pos - wm.self().pos);
  const auto& sp = g.server();
  auto sees_ball = [&](double body) {
    return neck_can_hold(ball_dir, body, rcss::ViewWidth::kNarrow, sp.visible_angle, sp.minneckang, sp.maxneckang,
                         kGuardSeesBallMargin);
  };
  const bool must_turn = !sees_ball(mem.guard_body) && sees_ball(-mem.guard_body);
  const bool may_turn = must_turn || (now - mem.guard_turned >= kTurnRoundHold && now % 4 == 0 && sees_ball(-mem.guard_body));
  const GuardSpot other = may_turn ? minimax_guard(ball, -mem.guard_body, mem.reach, band) : keep;
  const bool turn_round = must_turn || (may_turn && other.margin > keep.margin + kTurnRoundGain);
  const GuardSpot& spot = turn_round ? other : keep;
  if (turn_round) mem.guard_turned = now;
  mem.guard_body = spot.body;
  return goalie_move(wm, spot.pos, urgent ? 0.4 : 1.0, power, spot.body);
}

}  // namespace parallax::tactics
