#include "tactics/team_decision.h"

#include <algorithm>
#include <cmath>

#include "physics/ball_model.h"
#include "physics/intercept.h"
#include "skills/intercept.h"
#include "skills/kick.h"
#include "skills/movement.h"
#include "tactics/actions.h"
#include "tactics/defence.h"
#include "tactics/look.h"
#include "tactics/on_ball.h"
#include "tactics/penalty.h"
#include "tactics/play_mode_task.h"
#include "tactics/skill_bridge.h"
#include "tactics/support.h"
#include "tactics/tackle.h"

namespace parallax::tactics {

using rcss::PlayModeKind;
namespace cmd = rcss::cmd;

namespace {
const Vec2 kTheirGoal(52.5, 0.0);
const Vec2 kOurGoal(-52.5, 0.0);

bool in_our_penalty_area(const Vec2& p, double margin) {
  return p.x() < -36.0 + margin && std::fabs(p.y()) < 20.16 + margin;
}

// Cycles of a set play we wait before kicking, so teammates can take their positions.
constexpr int kSetPlayWait = 12;
// After our set-play kick the taker stays this far from the ball until another player has
// touched it: running into it after a dash is a free-kick fault (a touch, not only a kick).
constexpr double kTakerKeepAway = 2.5;
// Half the view cone we count on when judging what the neck can bring into view: the v18
// normal view is 120 degrees wide (player.cpp, change_view), less a margin.
constexpr double kViewHalfSafe = 45.0;
// The goalie narrows his view with the ball this close to our goal.
constexpr double kGoalieNarrowDistance = 35.0;
// Cycles of head start the announced receiver of a pass gets in who goes for the ball.
constexpr int kAnnouncedLead = 2;
// How long after his pass the passer leaves the ball to the others.
constexpr int kPasserStandDown = 15;
// The kick skill plans at most three kicks to give the ball its velocity.
constexpr int kMaxKicks = 3;
// Positioning far from the spot dashes at this many times a cycle's recovery (76 for the
// default type); a spot within this share of the distance to the ball counts as reached.
constexpr double kPositionPowerPerInc = 1.7;
constexpr double kPositionTolerancePerBallDistance = 0.1;
// The dash power of a step at a ball our refused kick says is just out of reach.
constexpr double kFailedKickStep = 40.0;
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

int TeamDecision::teammates_ahead(int* my_cycles) const {
  const int self = situation_.table.self_index();
  if (self < 0) return -1;
  const int mine = situation_.table.results()[static_cast<std::size_t>(self)].cycles;
  if (my_cycles) *my_cycles = mine;
  if (mine < 0) return -1;
  // The receiver a teammate announced for his pass goes for it unless another is clearly faster.
  auto announced = [&](int unum, int cycles) { return unum != 0 && unum == heard_receiver_ ? cycles - kAnnouncedLead : cycles; };
  const int my_rank = announced(situation_.rows[static_cast<std::size_t>(self)].unum, mine);
  int ahead = 0;
  for (std::size_t i = 0; i < situation_.rows.size(); ++i) {
    const auto& row = situation_.rows[i];
    if (!row.teammate || row.self || row.unum == 1) continue;  // the goalie stays home
    if (row.unum != 0 && row.unum == passer_unum_) continue;  // his pass: not his to chase
    const int raw = situation_.table.results()[i].cycles;
    if (raw < 0) continue;
    const int theirs = announced(row.unum, raw);
    // Ties go to the lower number so exactly one player goes.
    if (theirs < my_rank || (theirs == my_rank && row.unum != 0 && row.unum < situation_.rows[0].unum)) ++ahead;
  }
  return ahead;
}

bool TeamDecision::i_am_fastest(int* my_cycles) const { return teammates_ahead(my_cycles) == 0; }

void TeamDecision::remember_passer(const world::WorldModel& wm) {
  const long now = wm.game().cycles_sensed();
  const auto& path = situation_.table.path();
  const Vec2 vel = path.size() > 1 ? Vec2(path[1] - path[0]) : Vec2::Zero();
  if (wm.game().play_mode().kind != PlayModeKind::kPlayOn || now - passer_cycle_ > kPasserStandDown) passer_unum_ = 0;
  if (passer_unum_ != 0) {  // a pass that comes back to him is his again
    for (const auto& row : situation_.rows)
      if (row.unum == passer_unum_ && row.teammate && vel.dot(row.state.pos - path[0]) > 0.0) passer_unum_ = 0;
  }
  for (const auto& row : situation_.rows) {
    if (!row.teammate || row.self || row.unum == 0 || path.empty()) continue;
    if (just_kicked_by(row.state.pos, path[0], vel)) {
      passer_unum_ = row.unum;
      passer_cycle_ = now;
    }
  }
}

std::optional<rcss::Command> TeamDecision::tackle(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const auto& sp = g.server();
  if (wm.ball().age > 1 || wm.tackle_frozen()) return std::nullopt;  // frozen: it would be ignored
  // When an opponent contests the ball; otherwise kicking (after an intercept) keeps it, except
  // for a pass of theirs going by out of our kickable area (deflect_pass).
  double opp_dist = 1e9;
  for (const auto& o : wm.opponents())
    if (o.age <= 2) opp_dist = std::min(opp_dist, geom::dist(o.pos, wm.ball().pos));
  const double their_reach = sp.player_size + sp.ball_size + 0.8 + 0.3;
  const physics::PlayerState me = self_state(wm);
  const Vec2 b = wm.ball().pos;
  const double fail = physics::tackle_fail_probability(sp, me, b, false);
  if (opp_dist > their_reach) {
    // Nobody at it: only a pass of theirs going by, which the tackle deflects.
    if (wm.ball_kickable() || !deflect_pass(fail, b, wm.ball().vel.norm(), situation_.they_win_ball))
      return std::nullopt;
  } else {
    // A won tackle takes the ball off him; a failed one freezes us for tackle_cycles. Matches
    // showed that tackling often pays: 0.25 won 48 tackles a match, a stricter 0.2 judged at the
    // worst of the ball's possible positions only 12, and HELIOS entered our area more often.
    // In our third an opponent on the ball is about to shoot: a riskier tackle is worth it.
    const double max_fail = b.x() < -17.5 ? 0.4 : 0.3;
    if (fail > max_fail) return std::nullopt;
    // Through an attacker's back in our area: a charged foul is their indirect free kick there.
    if (in_our_penalty_area(b, 1.0)) {
      for (const auto& o : wm.opponents()) {
        if (o.age > 2) continue;
        const std::optional<double> body = o.body_age <= 2 ? o.body : std::nullopt;
        if (tackle_may_be_charged(me.pos, b, o.pos, body, opponent_type(wm, o.unum).kickable_area(sp),
                                  2.0 * sp.player_size, 0.3)) {
          events_.push_back("tackle time " + std::to_string(g.time()) + " withheld: foul risk");
          return std::nullopt;
        }
      }
    }
  }
  // Aimed like a kick: the direction whose ball the race gives the best outcome.
  physics::BallState ball;
  ball.pos = b;
  ball.vel = wm.ball().vel;
  const double max_rand = physics::tackle_max_rand(sp, g.self_type(), me, ball);
  const RaceField field = race_field(wm, run_profiles_);
  const TackleAim aim = aim_tackle(field, 0, me, ball, max_rand);
  // Said like a pass (choose_say): the teammate the race gives it to, else our goalie, who must
  // not catch it (a back pass).
  const int next = aim.outcome.next_holder;
  const bool to_mate = next > 0 && next < static_cast<int>(field.players.size()) &&
                       field.players[static_cast<std::size_t>(next)].teammate && field.players[static_cast<std::size_t>(next)].unum > 0;
  pass_receiver_ = to_mate ? field.players[static_cast<std::size_t>(next)].unum : 1;
  char buf[160];
  std::snprintf(buf, sizeof buf, "tackle time %d angle %.0f fail %.2f speed %.2f chance %.2f value %.1f", g.time(),
                aim.angle, fail, aim.vel.norm(), aim.outcome.chance, aim.outcome.value);
  events_.push_back(buf);
  return rcss::cmd::tackle(aim.angle, false);
}

std::optional<rcss::Command> TeamDecision::intercept(const world::WorldModel& wm, int predicted) {
  const long now = wm.game().cycles_sensed();
  if (now - last_intercept_cycle_ > 1) {  // a new intercept episode: log the prediction
    events_.push_back("intercept time " + std::to_string(wm.game().time()) + " predicted " +
                      std::to_string(predicted));
  }
  last_intercept_cycle_ = now;
  if (auto c = skills::intercept(make_skill_context(wm))) return c;
  // At the ball by our estimate, but the server has just refused our kick there: it is a little
  // farther off than we believe. A short step at it (a dash in its direction, the body kept)
  // until the next see corrects the estimate.
  if (wm.kick_failed()) {
    const Vec2 rel = wm.ball().pos - wm.self().pos;
    if (rel.norm() > 1e-3) return cmd::dash(kFailedKickStep, geom::angle_diff_deg(geom::dir_deg(rel), wm.self().body));
  }
  return face(wm, wm.ball().pos);
}

std::optional<rcss::Command> TeamDecision::position(const world::WorldModel& wm, Vec2 target) {
  const double d = geom::dist(wm.self().pos, target);
  // Far from his spot about three quarters of full power (as HELIOS base's off-ball moves): the
  // spot moves with the ball every cycle, and full power on every move had left our defenders
  // at the recovery threshold when an attack came.
  const double inc = wm.self().recovery * wm.game().self_type().stamina_inc_max;
  const double power = dash_power(wm, d > 5.0 ? std::min(100.0, kPositionPowerPerInc * inc) : 60.0, false,
                                  reserve_.recovering());
  // Far from the ball a spot within a tenth of the distance to it is close enough.
  const double tol = std::max(1.0, kPositionTolerancePerBallDistance * geom::dist(wm.self().pos, wm.ball().pos));
  if (auto c = go_to(wm, target, tol, power)) return c;
  return face(wm, wm.ball().known() ? wm.ball().pos : kTheirGoal);
}

std::optional<rcss::Command> TeamDecision::before_kick_off(const world::WorldModel& wm) {
  const bool ours = our_kickoff(wm);
  Vec2 target = formations_.kickoff_position(wm.game().unum(), ours);
  if (geom::dist(wm.self().pos, target) > 1.0 || !wm.self().localized)
    return cmd::move(target.x(), target.y());
  // The kick-off is on the centre spot, wherever the ball is now (after a goal, in a net).
  return face(wm, Vec2(0.0, 0.0));
}

std::optional<rcss::Command> TeamDecision::on_ball(const world::WorldModel& wm, bool set_play) {
  const long now = wm.game().cycles_sensed();
  KickIntent& k = kick_intent_;
  // Finish the kick under way within the kicks it was planned with: planned afresh every
  // cycle with up to three kicks, a sequence kept finding a two-kick plan and never kicked its
  // last (matches: kick-off passes of three preparing kicks that left at 1.8 m a cycle, 20
  // degrees off, and were intercepted).
  if (auto c = k.next(wm, now)) {
    pass_receiver_ = k.receiver;
    return c;
  }
  if (auto c = decide_on_ball(wm, situation_, run_profiles_, set_play, {}, held_cycles_)) {
    events_.push_back(c->summary);
    const OnBallAction& a = c->search.chain.front();
    // Holds in a row (a cycle between them, when the ball was not kickable, still counts).
    if (a.kind == OnBallKind::kHold) {
      held_cycles_ = now - last_hold_cycle_ <= 2 ? held_cycles_ + 1 : 1;
      last_hold_cycle_ = now;
    } else {
      held_cycles_ = 0;
    }
    if (a.kind == OnBallKind::kPass || a.kind == OnBallKind::kThrough) last_pass_cycle_ = now;
    if (c->kicks > 1) k = KickIntent{{a.target, a.speed, now, 1, std::min(c->kicks, kMaxKicks)}, c->receiver_unum};
    pass_receiver_ = c->receiver_unum;
    return c->command;
  }
  // Nothing to choose from (a ball we cannot kick after all): towards their goal.
  return kick_to(wm, kTheirGoal, 2.5);
}

std::optional<rcss::Command> TeamDecision::our_set_play(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const Vec2 ball = wm.ball().pos;
  const bool goalie_takes = g.goalie() && (g.play_mode().kind == PlayModeKind::kGoalKick ||
                                           in_our_penalty_area(ball, 0.0));
  const bool taker = g.goalie() ? goalie_takes
                                : world::nearest_teammate_to_ball(wm, 0, false) == g.unum() &&
                                      !(in_our_penalty_area(ball, 0.0) &&
                                        g.play_mode().kind != PlayModeKind::kKickOff);
  if (taker_lock_ && !wm.ball_kickable()) {  // kicked already (a goal kick still in the area)
    if (g.goalie()) return goalie_guard(wm, goalie_mem_);
    return play_on(wm);
  }
  if (g.goalie() && goalie_takes) return goalie_restart(wm);
  if (!taker) {
    if (g.goalie()) return goalie_play(wm);
    Vec2 target = shape().position(g.unum(), ball);
    // Onside for the restart's kick, except where the rules have no offside (rcssserver
    // OffsideRef: kick-ins, corners, goal kicks).
    const auto kind = g.play_mode().kind;
    if (kind != PlayModeKind::kKickIn && kind != PlayModeKind::kCornerKick && kind != PlayModeKind::kGoalKick)
      target.x() = std::min(target.x(), situation_.offside_line_x - 1.0);
    return position(wm, target);
  }
  if (wm.ball_kickable()) {
    const long waited = g.cycles_sensed() - mode_start_cycle_;
    const int wait = g.play_mode().kind == PlayModeKind::kKickOff ? 3 : kSetPlayWait;
    if (waited < wait) return face(wm, kTheirGoal);
    // Every restart kick, the kick-off included, is the chain search's (no dribble, no hold).
    // The kick-off's fixed long kick into their half's corner was intercepted at once when an
    // opponent stood near its line.
    return on_ball(wm, true);
  }
  if (auto c = go_to(wm, ball, 0.7, 100.0)) return c;
  return face(wm, kTheirGoal);
}

std::optional<rcss::Command> TeamDecision::their_set_play(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.goalie()) return goalie_play(wm);
  const Vec2 ball = wm.ball().pos;
  Vec2 target = shape().position(g.unum(), ball);
  // The likely receivers covered: a marker takes his mark's goal-side spot (the marking of
  // play on, from the same situation); the others keep their set-play formation spot.
  if (const Assignment* mark = my_mark(situation_, g.unum())) {
    int cycles = 0;
    teammates_ahead(&cycles);
    const DefenceTarget d = defence_target(situation_, g.unum(), formations_.role(g.unum()), target, ball, cycles);
    const auto kind = g.play_mode().kind;
    const bool no_offside = kind == PlayModeKind::kKickIn || kind == PlayModeKind::kCornerKick;
    if (mark->opponent_index >= 0 && set_play_marks(d.task, no_offside)) target = keep_out_of_goal_area(mark->spot, target);
  }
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

std::optional<rcss::Command> TeamDecision::goalie_restart(const world::WorldModel& wm) {
  if (auto c = goalie_with_ball(wm, goalie_mem_, mode_start_cycle_)) return c;
  return on_ball(wm, true);
}

std::optional<rcss::Command> TeamDecision::goalie_play(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.our_set_play() && in_our_penalty_area(wm.ball().pos, 0.0))  // goal kick or caught ball
    return goalie_restart(wm);
  // The ball at his feet in play and no catch: the chain search's kick (no dribble, no hold),
  // as every other kick of ours. His fixed one-kick clearance to the wing (3.0 m a cycle asked,
  // 0.8-2.5 given from where the ball lay) went to them 38 % of the time, and 1.25 goals a
  // match followed (s17a, 4 matches).
  if (wm.ball_kickable() && g.play_mode().kind == PlayModeKind::kPlayOn) {
    if (auto c = goalie_catch(wm, goalie_mem_, events_)) return c;
    return on_ball(wm, true);
  }
  return goalie_play_on(wm, situation_, goalie_mem_, events_);
}

std::optional<rcss::Command> TeamDecision::move_to(const world::WorldModel& wm, const Vec2& target, bool urgent) {
  if (!urgent) return position(wm, target);
  if (auto c = go_to(wm, target, 0.5, dash_power(wm, 100.0, true))) return c;
  return face(wm, wm.ball().pos);
}

std::optional<rcss::Command> TeamDecision::play_on(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.goalie()) {
    // After his own restart kick he may not touch the ball again (catch included) until
    // someone else has: guard the goal meanwhile.
    if (taker_lock_) {
      if (!taker_dashed_ && wm.ball_kickable()) return on_ball(wm, true);  // more kicks of his restart
      return goalie_guard(wm, goalie_mem_);
    }
    return goalie_play(wm);
  }
  // The taker of our last set play: more kicks of the same sequence are allowed, anything after
  // a dash (even running into the ball) is a free-kick fault until someone else touches it.
  const bool locked = taker_lock_;
  if (wm.ball_kickable() && !(locked && taker_dashed_)) return on_ball(wm, locked);
  if (locked) {
    const Vec2 ball = wm.ball().pos;
    const Vec2 away = wm.self().pos - ball;
    const Vec2 away_dir = away.norm() > 0.1 ? Vec2(away.normalized()) : Vec2(-1.0, 0.0);
    if (away.norm() < kTakerKeepAway + 0.5) {  // too close: step straight away from it
      if (auto c = go_to(wm, ball + away_dir * (kTakerKeepAway + 1.0), 0.3, 100.0)) return c;
    }
    Vec2 target = shape().position(g.unum(), ball);
    if (geom::dist(target, ball) < kTakerKeepAway) target = ball + away_dir * kTakerKeepAway;
    return position(wm, target);
  }
  if (auto t = tackle(wm)) return t;
  const Situation& s = situation_;
  int my_cycles = 0;
  bool fastest = i_am_fastest(&my_cycles);
  // Our own pass on its way: the receiver goes for it, not we (every teammate leaves the passer
  // out the same way), unless nobody else can get it.
  if (fastest && goalie_mem_.last_kicker == Kicker::kSelf && g.cycles_sensed() - last_pass_cycle_ <= kPasserStandDown) {
    for (std::size_t i = 0; i < s.rows.size(); ++i)
      if (s.rows[i].teammate && !s.rows[i].self && s.rows[i].unum != 1 && s.table.results()[i].cycles >= 0) fastest = false;
  }
  // The fastest of us goes for the ball, unless they have it clearly first: then the press
  // below decides who confronts the holder.
  if (fastest && (!s.they_win_ball || my_cycles <= s.their_cycles + 2)) return intercept(wm, my_cycles);
  const Vec2 ball = wm.ball().pos;
  Vec2 target = shape().position(g.unum(), ball);
  if (s.they_win_ball) {
    const DefenceTarget d =
        defence_target(s, g.unum(), formations_.role(g.unum()), target, ball, my_cycles);
    // The log names each change of task (and of the opponent marked), for the match's review.
    const Assignment* mark = d.task == DefenceTask::kMark ? my_mark(s, g.unum()) : nullptr;
    // For a mark the opponent's number (99 unknown); for the cover, the presser he covers.
    const int marked = mark ? (mark->opponent_unum > 0 ? mark->opponent_unum : 99) : d.task == DefenceTask::kCover ? s.presser : 0;
    if (d.task != last_defence_task_ || marked != last_marked_) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "defence time %d %s %d at (%.1f %.1f) ball (%.1f %.1f)", g.time(), to_string(d.task),
                    marked, d.pos.x(), d.pos.y(), ball.x(), ball.y());
      events_.push_back(buf);
      last_defence_task_ = d.task;
      last_marked_ = marked;
    }
    if (d.take_ball) return intercept(wm, my_cycles);
    return move_to(wm, d.pos, run_hard(d, wm.self().pos));
  }
  // A teammate has (or is getting) the ball: stand where a pass can reach us, ahead of the
  // formation spot and off the lanes they block; always onside.
  if (s.our_cycles >= 0 && g.unum() != 1) {
    SupportScene scene;
    for (const auto& o : wm.opponents())
      if (o.age <= 10) scene.opponents.push_back(o.pos);
    for (const auto& m : wm.teammates())
      if (m.age <= 10 && m.unum != g.unum()) scene.teammates.push_back(m.pos);
    scene.ball = s.table.fastest_teammate() >= 0
                     ? s.table.results()[static_cast<std::size_t>(s.table.fastest_teammate())].ball_pos
                     : ball;
    const long now = g.cycles_sensed();
    const std::optional<Vec2> previous =
        now - support_cycle_ <= 2 ? std::optional<Vec2>(support_spot_) : std::nullopt;
    target = support_position(target, formations_.role(g.unum()), s.offside_line_x, scene, previous);
    support_spot_ = target;
    support_cycle_ = now;
  }
  // Stay onside: not beyond the second-last opponent or the ball, whichever is further.
  target.x() = std::min(target.x(), s.offside_line_x - 0.8);
  return position(wm, target);
}

std::optional<rcss::Command> TeamDecision::body_command(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const ModeTask task = mode_task(g.play_mode(), g.side());
  if (task == ModeTask::kKickOffPlaces) return before_kick_off(wm);
  if (task == ModeTask::kIdle) return std::nullopt;
  if (!wm.self().localized) return cmd::turn(60);
  // Never seen: the body keeps still while the neck sweeps (look_commands). A ball lost after
  // being seen is searched for by the neck alone (ball_search.h): turning the body as well
  // (60 a cycle, before) made the sees repeat two directions; meanwhile the team's play goes on
  // with the estimate.
  if (!wm.ball().known()) return cmd::turn(0);
  if (ball_tracked(wm) && wm.ball().age > 6) {
    // Lost for a while and estimated behind us, beyond what the neck can bring into view: turn
    // the body towards the estimate (the view cone moves a wrong estimate on, so this searches).
    const double rel = geom::angle_diff_deg(geom::dir_deg(wm.ball().pos - wm.self().pos), wm.self().body);
    if (std::fabs(rel) > 90.0 + kViewHalfSafe) return cmd::turn(rel);
  }
  switch (task) {
    case ModeTask::kPlay: return play_on(wm);
    case ModeTask::kOurRestart: return our_set_play(wm);
    case ModeTask::kTheirRestart: return their_set_play(wm);
    case ModeTask::kPenaltyOurs: return penalty_play(wm, true, penalty_taker(our_penalty_kicks_));
    case ModeTask::kPenaltyTheirs:
    case ModeTask::kPenaltyBetween: return penalty_play(wm, false, 0);
    case ModeTask::kKickOffPlaces:
    case ModeTask::kIdle: break;
  }
  return position(wm, shape().position(g.unum(), wm.ball().pos));
}

std::vector<rcss::Command> TeamDecision::look_commands(const world::WorldModel& wm,
                                                       const std::optional<rcss::Command>& body) {
  const auto& self = wm.self();
  const auto& g = wm.game();
  const auto& type = g.self_type();
  const auto& sp = g.server();
  // Where the body will face after this cycle's turn.
  double body_next = self.body;
  if (body && body->kind == rcss::CommandKind::kTurn) {
    const double moment = std::atof(body->text.c_str() + 6);
    body_next += moment / (1.0 + type.inertia_moment * self.vel.norm());
  }
  std::vector<rcss::Command> out;
  double want = self.neck;
  rcss::ViewWidth width = wm.view_width();
  std::optional<FocusChoice> focus;
  if (!ball_tracked(wm)) {
    // The ball is lost: a wide view, a half circle per see (ball_search.h), starting on the side
    // where it is believed to be.
    width = rcss::ViewWidth::kWide;
    const double rel = wm.ball().known() ? geom::angle_diff_deg(geom::dir_deg(wm.ball().pos - self.pos), body_next) : 1.0;
    want = ball_search_.neck(g.cycles_sensed(), wm.last_see_cycle(), sp.minneckang, sp.maxneckang, rel >= 0 ? 1 : -1);
  } else {
    LookNeeds needs;
    if (const Assignment* mark = my_mark(situation_, g.unum()))
      if (mark->opponent_index >= 0 && mark->opponent_index < static_cast<int>(wm.opponents().size()))
        needs.mark_opponent = mark->opponent_index;
    needs.we_attack = wm.ball_kickable() ||
                      (situation_.our_cycles >= 0 && (situation_.their_cycles < 0 || situation_.our_cycles <= situation_.their_cycles));
    // The goalie with the ball near our goal sees every cycle: a shot's velocity is measured
    // the cycle after the kick, not two later.
    needs.goalie_guard = g.goalie() && g.play_mode().kind == PlayModeKind::kPlayOn &&
                         wm.ball().info_age() <= 3 && geom::dist(wm.ball().pos, kOurGoal) < kGoalieNarrowDistance;
    if (g.play_mode().kind == PlayModeKind::kPlayOn) {
      int my_cycles = -1;
      const int ahead = teammates_ahead(&my_cycles);
      needs.on_ball = wm.ball_kickable() || (ahead == 0 && my_cycles >= 0 && my_cycles <= kOnBallSoonCycles);
    }
    const std::vector<ViewTarget> targets = view_targets(wm, needs);
    ViewSetup setup;
    setup.self = self.pos;
    setup.self_vel = self.vel;
    setup.body_next = body_next;
    setup.neck_min = sp.minneckang;
    setup.neck_max = sp.maxneckang;
    setup.visible_angle = sp.visible_angle;
    setup.visible_distance = sp.visible_distance;
    setup.cycles_since_see = wm.last_see_cycle() < 0 ? 0 : static_cast<int>(g.cycles_sensed() - wm.last_see_cycle());
    setup.current = wm.view_width();
    setup.ball_decay = sp.ball_decay;
    // Narrow only while the neck can hold the ball in it (90 + 30 degrees from the body): with
    // the ball farther round, a wider view is his only way to see it.
    if (needs.goalie_guard && neck_can_hold(geom::dir_deg(wm.ball().pos - self.pos), body_next, rcss::ViewWidth::kNarrow,
                                            sp.visible_angle, sp.minneckang, sp.maxneckang))
      setup.normal_ok = setup.wide_ok = false;
    // On the ball, or about to be: a see every cycle (the narrow view; the ball within the
    // visible distance is in every see, in the cone or not), as HELIOS's View_Synch. Left to the
    // planner, our field players had the wide view in force at 65 % of their kicks (s20e, match
    // 1): ball and body a cycle or two old, 76 kicks a match refused by the server (the ball out
    // of reach) and one kick in ten sent 8 degrees or more off its aim.
    if (needs.on_ball) setup.normal_ok = setup.wide_ok = false;
    const ViewPlan plan = plan_view(setup, targets);
    want = plan.neck;
    width = plan.width;
    if (plan.next_see_in == 1)
      focus = choose_focus(self.pos + self.vel, body_next + want, view_half_angle(width, sp.visible_angle), targets,
                           sp.visible_distance, sp.max_focus_dist);
  }
  if (width != wm.view_width()) out.push_back(cmd::change_view(width));
  want = std::clamp(want, sp.minneckang, sp.maxneckang);
  if (std::fabs(want - self.neck) >= 0.5) out.push_back(cmd::turn_neck(want - self.neck));
  if (focus) {
    // The focus direction is relative to the neck, so it turns with the head; the server clamps
    // it to the cone of the width in force when it reads the command (sent after change_view).
    const double ddist = focus->dist - self.focus_dist, ddir = focus->dir - self.focus_dir;
    if (std::fabs(ddist) > 0.3 || std::fabs(ddir) > 1.0) out.push_back(cmd::change_focus(ddist, ddir));
  }
  return out;
}

std::vector<rcss::Command> TeamDecision::decide(const world::WorldModel& wm) {
  const auto& g = wm.game();
  if (g.play_mode() != last_mode_) {
    if (g.play_mode().kind == PlayModeKind::kGoal) conceded_last_goal_ = g.play_mode().side != g.side();
    if (g.play_mode().kind == PlayModeKind::kPenaltySetup && g.play_mode().side == g.side()) ++our_penalty_kicks_;
    last_mode_ = g.play_mode();
    mode_start_cycle_ = g.cycles_sensed();
  }
  const Situation before = std::move(situation_);
  situation_ = build_situation(wm, formations_, &before);
  pass_receiver_ = 0;
  heard_receiver_ = wm.heard_pass_receiver(kPasserStandDown).value_or(0);
  remember_passer(wm);
  if (g.play_mode().kind != PlayModeKind::kPlayOn) {
    // A restart's kick is the restarting side's, seen or not: after our kick-in to the goalie
    // (its kick unseen by him) he had caught the ball, a back pass.
    const ModeTask task = mode_task(g.play_mode(), g.side());
    const Kicker restarter = task == ModeTask::kOurRestart ? Kicker::kTeammate
                             : task == ModeTask::kTheirRestart ? Kicker::kOpponent : Kicker::kNone;
    if (goalie_mem_.last_kicker != Kicker::kSelf || restarter != Kicker::kTeammate) goalie_mem_.last_kicker = restarter;
    goalie_mem_.kicker_before_last = Kicker::kNone;
  } else if (wm.heard_pass_receiver(0)) {
    // A teammate says he has just passed or tackled: his kick, whether we saw it or not, and
    // before what we see now (the attacker he tackled the ball off is still beside it).
    if (goalie_mem_.last_kicker != Kicker::kTeammate) {
      goalie_mem_.kicker_before_last = goalie_mem_.last_kicker;
      goalie_mem_.last_kicker = Kicker::kTeammate;
    }
  } else if (const Kicker k = ball_toucher(wm); k != Kicker::kNone && k != goalie_mem_.last_kicker) {
    goalie_mem_.kicker_before_last = goalie_mem_.last_kicker;
    goalie_mem_.last_kicker = k;
  }
  reserve_.update(wm.self().stamina, g.server().stamina_max);
  std::vector<rcss::Command> out;
  const auto body = body_command(wm);
  if (body) out.push_back(*body);
  // The taker lock (see play_on): set by a kick in our own restart, kept through more kicks,
  // marked by a dash, lifted when another player is at the ball or play stops again.
  const bool kick = body && (body->kind == rcss::CommandKind::kKick);
  if (kick && goalie_mem_.last_kicker != Kicker::kSelf) {
    goalie_mem_.kicker_before_last = goalie_mem_.last_kicker;
    goalie_mem_.last_kicker = Kicker::kSelf;
  }
  if (g.our_set_play() && kick) {
    taker_lock_ = true;
    taker_dashed_ = false;
    lock_mode_ = g.play_mode();
  } else if (taker_lock_) {
    const Kicker k = ball_toucher(wm);
    const bool same_restart = g.play_mode().kind == PlayModeKind::kPlayOn || g.play_mode() == lock_mode_;
    if (!same_restart || k == Kicker::kTeammate || k == Kicker::kOpponent || k == Kicker::kBoth) taker_lock_ = false;
    if (body && body->kind == rcss::CommandKind::kDash) taker_dashed_ = true;
  }
  for (auto& c : look_commands(wm, body)) out.push_back(std::move(c));
  return out;
}

}  // namespace parallax::tactics
