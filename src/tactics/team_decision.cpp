#include "tactics/team_decision.h"

#include <algorithm>
#include <cmath>

#include "physics/ball_model.h"
#include "physics/intercept.h"
#include "skills/intercept.h"
#include "skills/kick.h"
#include "skills/movement.h"
#include "tactics/skill_bridge.h"

namespace parallax::tactics {

using rcss::PlayModeKind;
namespace cmd = rcss::cmd;

namespace {
const Vec2 kTheirGoal(52.5, 0.0);
const Vec2 kOurGoal(-52.5, 0.0);

bool in_our_penalty_area(const Vec2& p, double margin) {
  return p.x() < -36.0 + margin && std::fabs(p.y()) < 20.16 + margin;
}

// Turn towards `target`, or dash there; nullopt when within `tol`.
std::optional<rcss::Command> go_to(const world::WorldModel& wm, const Vec2& target, double tol,
                                   double power) {
  return skills::go_to_point(make_skill_context(wm), target, tol, power);
}

// A body command that keeps facing `target` (a zero turn when already facing it, so the cycle
// still has its body command).
rcss::Command face(const world::WorldModel& wm, const Vec2& target) {
  if (auto c = skills::face_point(make_skill_context(wm), target)) return *c;
  return rcss::cmd::turn(0);
}

// Kick so that the ball leaves at `speed` towards `target` (up to three kicks; this cycle's one).
rcss::Command kick_to(const world::WorldModel& wm, const Vec2& target, double speed) {
  const Vec2 vel = geom::polar(speed, geom::dir_deg(target - wm.ball().pos));
  const auto ctx = make_skill_context(wm);
  if (auto c = skills::kick_to_velocity(ctx, vel)) return *c;
  if (auto c = skills::fastest_kick(ctx, geom::dir_deg(vel)).first()) return *c;
  return rcss::cmd::kick(100, geom::angle_diff_deg(geom::dir_deg(vel), wm.self().body));
}

double dash_power(const world::WorldModel& wm, double wanted, bool urgent) {
  return skills::sustainable_dash_power(make_skill_context(wm), wanted, urgent);
}

// Cycles of a set play we wait before kicking, so teammates can take their positions.
constexpr int kSetPlayWait = 12;
// After our set-play kick the kicker must not touch the ball again before someone else does
// (free-kick fault): keep it off the ball this long.
constexpr int kAfterSetPlayKick = 12;
// Half the view cone we count on when judging what the neck can bring into view: the v18
// normal view is 120 degrees wide (player.cpp, change_view), less a margin.
constexpr double kViewHalfSafe = 45.0;
}  // namespace

bool TeamDecision::our_kickoff(const world::WorldModel& wm) const {
  const auto& g = wm.game();
  const auto& mode = g.play_mode();
  if (mode.kind == PlayModeKind::kKickOff) return mode.side == g.side();
  if (mode.kind == PlayModeKind::kGoal) return mode.side != g.side();  // conceded: we restart
  // before_kick_off: left starts the first half, right the second; after a goal, the side that
  // conceded it.
  if (g.time() == 0) return g.side() == rcss::Side::kLeft;
  if (g.time() == g.server().half_time_cycles()) return g.side() == rcss::Side::kRight;
  return conceded_last_goal_;
}

int TeamDecision::nearest_teammate_to_ball(const world::WorldModel& wm, bool include_goalie) const {
  const Vec2 ball = wm.ball().pos;
  int best = wm.game().unum();
  double best_d = (include_goalie || !wm.game().goalie()) ? geom::dist(wm.self().pos, ball) : 1e9;
  for (const auto& t : wm.teammates()) {
    if (t.unum == 0 || t.age > 5 || (!include_goalie && t.goalie)) continue;
    const double d = geom::dist(t.pos, ball);
    if (d < best_d - 0.01 || (std::fabs(d - best_d) < 0.01 && t.unum < best)) {
      best_d = d;
      best = t.unum;
    }
  }
  return best;
}

int TeamDecision::teammates_ahead(int* my_cycles) const {
  const int self = table_.self_index();
  if (self < 0) return -1;
  const int mine = table_.results()[static_cast<std::size_t>(self)].cycles;
  if (my_cycles) *my_cycles = mine;
  if (mine < 0) return -1;
  int ahead = 0;
  for (std::size_t i = 0; i < table_rows_.size(); ++i) {
    const auto& row = table_rows_[i];
    if (!row.teammate || row.self || row.unum == 1) continue;  // the goalie stays home
    const int theirs = table_.results()[i].cycles;
    if (theirs < 0) continue;
    // Ties go to the lower number so exactly one player goes.
    if (theirs < mine || (theirs == mine && row.unum != 0 && row.unum < table_rows_[0].unum)) ++ahead;
  }
  return ahead;
}

bool TeamDecision::i_am_fastest(int* my_cycles) const { return teammates_ahead(my_cycles) == 0; }

bool TeamDecision::second_fastest() const {
  int mine = 0;
  return teammates_ahead(&mine) == 1 && mine <= 15;
}

std::optional<rcss::Command> TeamDecision::tackle(const world::WorldModel& wm) const {
  const auto& g = wm.game();
  const auto& sp = g.server();
  if (wm.ball().age > 1) return std::nullopt;
  // Only when an opponent contests the ball: otherwise kicking (after an intercept) keeps it.
  double opp_dist = 1e9;
  for (const auto& o : wm.opponents())
    if (o.age <= 2) opp_dist = std::min(opp_dist, geom::dist(o.pos, wm.ball().pos));
  const double their_reach = sp.player_size + sp.ball_size + 0.8 + 0.3;
  if (opp_dist > their_reach) return std::nullopt;
  const physics::PlayerState me = self_state(wm);
  const double fail = physics::tackle_fail_probability(sp, me, wm.ball().pos, false);
  if (fail > 0.25) return std::nullopt;
  // Towards their goal when the tackle angle allows, else sideways away from our goal.
  const double goal_dir = geom::dir_deg(Vec2(52.5, 0.0) - wm.ball().pos);
  const double angle = std::clamp(geom::angle_diff_deg(goal_dir, me.body), -90.0, 90.0);
  return rcss::cmd::tackle(angle, false);
}

std::optional<rcss::Command> TeamDecision::intercept(const world::WorldModel& wm, int predicted) {
  const long now = wm.game().cycles_sensed();
  if (now - last_intercept_cycle_ > 1) {  // a new intercept episode: log the prediction
    events_.push_back("intercept time " + std::to_string(wm.game().time()) + " predicted " +
                      std::to_string(predicted));
  }
  last_intercept_cycle_ = now;
  if (auto c = skills::intercept(make_skill_context(wm))) return c;
  return face(wm, wm.ball().pos);
}

std::optional<rcss::Command> TeamDecision::position(const world::WorldModel& wm, Vec2 target) {
  const double d = geom::dist(wm.self().pos, target);
  const double power = dash_power(wm, d > 5.0 ? 100.0 : 60.0, false);
  if (auto c = go_to(wm, target, 1.0, power)) return c;
  return face(wm, wm.ball().known() ? wm.ball().pos : kTheirGoal);
}

std::optional<rcss::Command> TeamDecision::before_kick_off(const world::WorldModel& wm) {
  const bool ours = our_kickoff(wm);
  Vec2 target = formation_.kickoff_position(wm.game().unum(), ours);
  if (geom::dist(wm.self().pos, target) > 1.0 || !wm.self().localized)
    return cmd::move(target.x(), target.y());
  if (wm.ball().known() && wm.ball().age < 10) return face(wm, wm.ball().pos);
  return cmd::turn(60);  // look around until the ball is found
}

std::optional<rcss::Command> TeamDecision::on_ball(const world::WorldModel& wm) {
  const auto& self = wm.self();
  const Vec2 ball = wm.ball().pos;
  const double goal_dist = geom::dist(ball, kTheirGoal);
  // Shoot at the goal corner farther from their goalie.
  if (goal_dist < 22.0) {
    double goalie_y = 0.0;
    for (const auto& o : wm.opponents())
      if (o.goalie && o.age < 10) goalie_y = o.pos.y();
    const Vec2 target(52.5, goalie_y > 0 ? -5.5 : 5.5);
    return kick_to(wm, target, 3.0);
  }
  // Pass to the teammate ahead with the freest lane.
  double best_score = -1e9;
  std::optional<Vec2> best;
  for (const auto& t : wm.teammates()) {
    if (t.age > 3 || t.goalie) continue;
    const Vec2 to = t.pos - ball;
    const double d = to.norm();
    if (d < 6.0 || d > 30.0 || t.pos.x() < self.pos.x() - 8.0) continue;
    double lane = 1e9;
    for (const auto& o : wm.opponents()) {
      if (o.age > 8) continue;
      const Vec2 rel = o.pos - ball;
      const double along = std::clamp(rel.dot(to) / (d * d), 0.0, 1.0);
      lane = std::min(lane, (rel - along * to).norm() - along * d * 0.25);
    }
    if (lane < 2.0) continue;
    const double score = t.pos.x() + 0.3 * std::min(lane, 8.0) - 0.1 * std::fabs(t.pos.y());
    if (score > best_score) {
      best_score = score;
      best = t.pos;
    }
  }
  double nearest_opp = 1e9;
  for (const auto& o : wm.opponents())
    if (o.age < 5) nearest_opp = std::min(nearest_opp, geom::dist(o.pos, ball));
  // Under pressure deep in our half: clear long and wide, away from our goal.
  if (ball.x() < -25.0 && nearest_opp < 4.0 && !(best && best->x() > ball.x() + 10.0)) {
    const Vec2 wing(std::min(ball.x() + 35.0, 10.0), ball.y() >= 0 ? 30.0 : -30.0);
    return kick_to(wm, wing, 3.0);
  }
  if (best && (nearest_opp < 6.0 || best->x() > self.pos.x() + 5.0)) {
    const double d = geom::dist(*best, ball);
    const double decay = wm.game().server().ball_decay;
    return kick_to(wm, *best, std::min(3.0, d * (1.0 - decay) + 0.9));
  }
  // Dribble: push the ball a few metres into the freest direction towards goal.
  const double goal_dir = geom::dir_deg(kTheirGoal - ball);
  double best_dir = goal_dir, best_free = -1e9;
  for (int k = -4; k <= 4; ++k) {
    const double dir = goal_dir + 20.0 * k;
    const Vec2 spot = ball + geom::polar(4.0, dir);
    if (std::fabs(spot.y()) > 32.0 || spot.x() > 51.0) continue;
    double free = 10.0;
    for (const auto& o : wm.opponents())
      if (o.age < 5) free = std::min(free, geom::dist(o.pos, spot));
    free -= 0.02 * std::fabs(k) * 20.0;
    if (free > best_free) {
      best_free = free;
      best_dir = dir;
    }
  }
  if (nearest_opp < 2.5) return kick_to(wm, ball + geom::polar(20.0, best_dir), 2.2);
  return kick_to(wm, ball + geom::polar(10.0, best_dir), 0.85);
}

std::optional<rcss::Command> TeamDecision::our_set_play(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const Vec2 ball = wm.ball().pos;
  const bool goalie_takes = g.goalie() && (g.play_mode().kind == PlayModeKind::kGoalKick ||
                                           in_our_penalty_area(ball, 0.0));
  const bool taker = g.goalie() ? goalie_takes
                                : nearest_teammate_to_ball(wm, false) == g.unum() &&
                                      !(in_our_penalty_area(ball, 0.0) &&
                                        g.play_mode().kind != PlayModeKind::kKickOff);
  if (!taker) {
    if (g.goalie()) return goalie_play(wm);
    return position(wm, formation_.position(g.unum(), ball));
  }
  if (wm.ball_kickable()) {
    const long waited = g.cycles_sensed() - mode_start_cycle_;
    const int wait = g.play_mode().kind == PlayModeKind::kKickOff ? 3 : kSetPlayWait;
    if (waited < wait) return face(wm, kTheirGoal);
    set_play_kick_cycle_ = g.cycles_sensed();
    return on_ball(wm);
  }
  if (auto c = go_to(wm, ball, 0.7, 100.0)) return c;
  return face(wm, kTheirGoal);
}

std::optional<rcss::Command> TeamDecision::their_set_play(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.goalie()) return goalie_play(wm);
  const Vec2 ball = wm.ball().pos;
  Vec2 target = formation_.position(g.unum(), ball);
  // Keep 9.15 m (plus a margin for our estimate) from the ball, and out of their penalty area at
  // their goal kick.
  const double keep = g.server().offside_kick_margin + 1.0;
  if (geom::dist(target, ball) < keep) {
    Vec2 away = target - ball;
    if (away.norm() < 0.1) away = Vec2(-1, 0);
    target = ball + away.normalized() * keep;
  }
  if (g.play_mode().kind == PlayModeKind::kGoalKick && target.x() > 35.0 &&
      std::fabs(target.y()) < 21.0)
    target.x() = 34.0;
  return position(wm, target);
}

std::optional<rcss::Command> TeamDecision::goalie_play(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const auto& sp = g.server();
  const auto& self = wm.self();
  const Vec2 ball = wm.ball().pos;
  const bool play_on = g.play_mode().kind == PlayModeKind::kPlayOn;
  const double ball_dist = geom::dist(ball, self.pos);
  const double catch_reach = sp.catchable_area_l * g.self_type().catchable_area_l_stretch;
  if (play_on && wm.ball().age == 0 && ball_dist < catch_reach - 0.1 &&
      in_our_penalty_area(ball, -0.3) && g.cycles_sensed() - last_catch_cycle_ > sp.catch_ban_cycle) {
    last_catch_cycle_ = g.cycles_sensed();
    return cmd::catch_ball(geom::angle_diff_deg(geom::dir_deg(ball - self.pos), self.body));
  }
  if (wm.ball_kickable() && (play_on || g.our_set_play())) {
    if (!play_on && g.cycles_sensed() - mode_start_cycle_ < 25) return face(wm, Vec2(0, 0));
    set_play_kick_cycle_ = g.cycles_sensed();
    const Vec2 target(-15.0, ball.y() >= 0 ? 28.0 : -28.0);
    return kick_to(wm, target, 3.0);
  }
  int my_cycles = 0;
  // Leave the goal only for a ball we reach before every opponent: a goalie dribbled round
  // outside his goal concedes more than one who waits on the line.
  const int opp_cycles = table_.opponent_cycles();
  if (play_on && in_our_penalty_area(ball, 2.0) && i_am_fastest(&my_cycles) &&
      (opp_cycles < 0 || my_cycles < opp_cycles))
    return intercept(wm, my_cycles);
  if (g.our_set_play() && in_our_penalty_area(ball, 0.0)) {  // goal kick or caught ball
    if (auto c = go_to(wm, ball, 0.7, 100.0)) return c;
    return face(wm, Vec2(0, 0));
  }
  // Stand on the line from the goal centre to the ball, further out as the ball comes closer.
  const Vec2 to_ball = ball - kOurGoal;
  // Close to the line for near balls (a shot cannot be lobbed or dribbled round him), a little
  // further out for far ones.
  const double r = std::clamp(0.12 * to_ball.norm(), 1.0, 4.0);
  Vec2 target = kOurGoal + (to_ball.norm() > 0.1 ? Vec2(to_ball.normalized() * r) : Vec2(r, 0));
  target.x() = std::max(target.x(), -51.5);
  if (auto c = go_to(wm, target, 0.6, dash_power(wm, 80.0, false))) return c;
  return face(wm, ball);
}

std::optional<rcss::Command> TeamDecision::play_on(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.goalie()) return goalie_play(wm);
  const bool just_kicked_set_play = g.cycles_sensed() - set_play_kick_cycle_ < kAfterSetPlayKick;
  if (wm.ball_kickable() && !just_kicked_set_play) return on_ball(wm);
  if (!just_kicked_set_play) {
    if (auto t = tackle(wm)) return t;
  }
  int my_cycles = 0;
  if (!just_kicked_set_play && i_am_fastest(&my_cycles)) return intercept(wm, my_cycles);
  Vec2 target = formation_.position(g.unum(), wm.ball().pos);
  // When they will have the ball first, the second-fastest of us presses the ball too, and the
  // defenders step between the ball and our goal.
  const int opp = table_.opponent_cycles();
  if (opp >= 0 && (table_.teammate_cycles() < 0 || opp < table_.teammate_cycles())) {
    if (second_fastest()) return intercept(wm, my_cycles);
    const auto role = formation_.slot(g.unum()).role;
    if (role == Role::kDefender || role == Role::kMidfielder) {
      const Vec2 ball = wm.ball().pos;
      // Blend the home spot towards the ball-goal line, more the closer the ball is to our goal.
      const double w = std::clamp((20.0 - ball.x()) / 50.0, 0.0, 0.6);
      const double along = std::clamp((target.x() - kOurGoal.x()) / std::max(1.0, ball.x() - kOurGoal.x()),
                                      0.2, 0.95);
      const Vec2 on_line = kOurGoal + (ball - kOurGoal) * along;
      target = (1.0 - w) * target + w * on_line;
    }
  }
  // Stay onside: not beyond the second-last opponent or the ball, whichever is further.
  std::vector<double> opp_x;
  for (const auto& o : wm.opponents())
    if (o.age < 20) opp_x.push_back(o.pos.x());
  std::sort(opp_x.rbegin(), opp_x.rend());
  const double second_last = opp_x.size() >= 2 ? opp_x[1] : 0.0;
  const double offside_line = std::max({wm.ball().pos.x(), second_last, 0.0});
  target.x() = std::min(target.x(), offside_line - 0.8);
  return position(wm, target);
}

std::optional<rcss::Command> TeamDecision::body_command(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const auto kind = g.play_mode().kind;
  if (kind == PlayModeKind::kBeforeKickOff || kind == PlayModeKind::kGoal)
    return before_kick_off(wm);
  if (kind == PlayModeKind::kTimeOver) return std::nullopt;
  if (!wm.self().localized) return cmd::turn(60);
  if (!wm.ball().known() || wm.ball().age > 20) return cmd::turn(60);
  if (wm.ball().age > 6) {
    // Lost for a while and estimated behind us, beyond what the neck can bring into view: turn
    // the body towards the estimate (the view cone moves a wrong estimate on, so this searches).
    const double rel = geom::angle_diff_deg(geom::dir_deg(wm.ball().pos - wm.self().pos), wm.self().body);
    if (std::fabs(rel) > 90.0 + kViewHalfSafe) return cmd::turn(rel);
  }
  if (kind == PlayModeKind::kPlayOn || kind == PlayModeKind::kDropBall) return play_on(wm);
  if (g.our_set_play()) return our_set_play(wm);
  if (g.their_set_play()) return their_set_play(wm);
  return position(wm, formation_.position(g.unum(), wm.ball().pos));
}

std::optional<rcss::Command> TeamDecision::neck_command(const world::WorldModel& wm,
                                                        const std::optional<rcss::Command>& body) {
  const auto& self = wm.self();
  const auto& type = wm.game().self_type();
  // Where the body will face after this cycle's turn.
  double body_next = self.body;
  if (body && body->kind == rcss::CommandKind::kTurn) {
    const double moment = std::atof(body->text.c_str() + 6);
    body_next += moment / (1.0 + type.inertia_moment * self.vel.norm());
  }
  double want;
  if (wm.ball().known() && wm.ball().age <= 12) {
    // Seen lately: look where it is, or where it is estimated to be. An estimate the cone should
    // have confirmed is moved out of the cone by the world model, so repeated looks search.
    want = geom::angle_diff_deg(geom::dir_deg(wm.ball().pos - self.pos), body_next);
  } else {
    // Scan: sweep the head from one side to the other, a view width per step.
    want = self.neck + neck_scan_ * 60.0;
    if (want > 90.0 || want < -90.0) {
      neck_scan_ = -neck_scan_;
      want = self.neck + neck_scan_ * 60.0;
    }
  }
  want = std::clamp(want, -90.0, 90.0);
  const double moment = want - self.neck;
  if (std::fabs(moment) < 0.5) return std::nullopt;
  return cmd::turn_neck(moment);
}

std::vector<rcss::Command> TeamDecision::decide(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.play_mode() != last_mode_) {
    if (g.play_mode().kind == PlayModeKind::kGoal) conceded_last_goal_ = g.play_mode().side != g.side();
    last_mode_ = g.play_mode();
    mode_start_cycle_ = g.cycles_sensed();
  }
  table_rows_ = intercept_players(wm);
  table_.update(g.server(), physics::BallState{wm.ball().pos, wm.ball().vel}, table_rows_);
  std::vector<rcss::Command> out;
  const auto body = body_command(wm);
  if (body) out.push_back(*body);
  if (auto neck = neck_command(wm, body)) out.push_back(*neck);
  return out;
}

}  // namespace parallax::tactics
