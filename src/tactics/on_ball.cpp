// The on-ball decision; see on_ball.h.
#include "tactics/on_ball.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/ball_model.h"
#include "skills/kick.h"
#include "tactics/actions.h"
#include "tactics/skill_bridge.h"

namespace parallax::tactics {

namespace {
constexpr int kMaxMateAge = 10;
constexpr int kMaxOppAge = 30;
constexpr double kMaxOppUncertainty = 8.0;
constexpr double kMaxMateUncertainty = 2.0;
constexpr double kRunningSpeed = 0.4;  // m a cycle: a teammate this fast is taken to face his run

bool in_their_penalty_area(const Vec2& p) { return p.x() > 36.0 && std::fabs(p.y()) < 20.16; }
}  // namespace

const RunProfile& RunProfiles::of(const world::WorldModel& wm, const rcss::PlayerType& type) {
  for (auto& [t, p] : cache_)
    if (t == &type) return p;
  cache_.emplace_back(&type, RunProfile(wm.game().server(), type));
  return cache_.back().second;
}

namespace {

// What every row has from the world model and its type; the caller adds the rest.
RacePlayer race_player(const world::WorldModel& wm, RunProfiles& profiles, const rcss::PlayerType& type,
                       const Vec2& pos, const Vec2& vel, std::optional<double> body) {
  RacePlayer p;
  p.pos = pos;
  p.vel = vel;
  p.body = body;
  p.run = &profiles.of(wm, type);
  p.decay = type.player_decay;
  p.inertia = type.inertia_moment;
  p.control = type.kickable_area(wm.game().server());
  return p;
}

std::optional<double> fresh_body(const world::PlayerState& p) {
  return p.body && p.body_age <= 2 ? p.body : std::nullopt;
}

}  // namespace

std::optional<double> mate_race_body(const world::PlayerState& p) {
  if (auto b = fresh_body(p)) return b;
  if (p.vel.norm() >= kRunningSpeed) return geom::dir_deg(p.vel);
  return std::nullopt;
}

RaceField race_field(const world::WorldModel& wm, RunProfiles& profiles) {
  const auto& g = wm.game();
  const auto& sp = g.server();
  RaceField f;
  f.sp = &sp;
  RacePlayer me = race_player(wm, profiles, g.self_type(), wm.self().pos, wm.self().vel, wm.self().body);
  me.teammate = me.self = true;
  me.unum = g.unum();
  me.goalie = g.goalie();
  f.players.push_back(me);
  for (const auto& t : wm.teammates()) {
    if (t.age > kMaxMateAge) continue;
    RacePlayer p = race_player(wm, profiles, g.player_type(g.our_type_id(t.unum)), t.pos, t.vel, mate_race_body(t));
    p.uncertainty = std::min(kMaxMateUncertainty, t.pos_sigma);
    p.teammate = true;
    p.goalie = t.goalie;
    p.unum = t.unum;
    f.players.push_back(p);
  }
  for (const auto& o : wm.opponents()) {
    if (o.age > kMaxOppAge) continue;
    const auto& type = opponent_type(wm, o.unum);
    RacePlayer p = race_player(wm, profiles, type, o.pos, o.vel, fresh_body(o));
    if (o.goalie && in_their_penalty_area(o.pos)) p.control = physics::catchable_reach(sp, type);
    // Plan against the region he may be in: the estimate's error, grown while unseen.
    p.uncertainty = std::min(kMaxOppUncertainty, 2.0 * o.pos_sigma);
    p.goalie = o.goalie;
    p.unum = o.unum;
    f.players.push_back(p);
  }
  f.ball_error = std::min(2.0, 2.0 * wm.ball().pos_sigma);
  // Half the full-power kick noise radius: its typical size, not its worst.
  f.kick_noise = 0.5 * g.self_type().kick_rand;
  return f;
}

std::optional<OnBallChoice> decide_on_ball(const world::WorldModel& wm, const Situation& s, RunProfiles& profiles,
                                           bool set_play, const ChainOptions& opt_in, int held_cycles) {
  if (!wm.ball_kickable()) return std::nullopt;
  const auto& g = wm.game();
  const RaceField field = race_field(wm, profiles);
  HolderState root;
  root.holder = 0;
  root.ball = wm.ball().pos;
  root.ball_vel = wm.ball().vel;
  root.body = wm.self().body;
  root.kick_accel = physics::max_kick_accel(g.server(), g.self_type(), self_state(wm), root.ball);
  root.can_dribble = root.can_hold = !set_play;
  root.offside_x = s.offside_line_x;
  root.held_cycles = held_cycles;
  root.goal_kick = g.our_set_play() && g.play_mode().kind == rcss::PlayModeKind::kGoalKick;
  ChainOptions opt = opt_in;
  if (set_play) opt.first.dribbles = opt.first.hold = false;
  OnBallChoice c;
  c.search = search_chain(field, root, opt);
  if (c.search.chain.empty()) return std::nullopt;
  const OnBallAction& a = c.search.chain.front();
  if (a.kind == OnBallKind::kHold) {
    const auto ctx = make_skill_context(wm);
    auto h = skills::hold_ball(ctx);
    c.command = h ? *h : face(wm, Vec2(52.5, 0.0));
  } else {
    // The kick skill's plan, once: its first kick now, and how many it takes (a sequence of
    // several is finished as chosen, see KickSequence in actions.h).
    const Vec2 vel = geom::polar(a.speed, geom::dir_deg(a.target - root.ball));
    const skills::KickPlan plan = skills::plan_kick(make_skill_context(wm), vel);
    const auto first = plan.first();
    c.command = first ? *first : kick_to(wm, a.target, a.speed);
    c.kicks = static_cast<int>(plan.kicks.size());
    if (a.kind != OnBallKind::kDribble && a.kind != OnBallKind::kShot && a.next_holder > 0 &&
        a.next_holder < static_cast<int>(field.players.size())) {
      const RacePlayer& r = field.players[static_cast<std::size_t>(a.next_holder)];
      if (r.teammate && !r.self) c.receiver_unum = r.unum;
    }
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "onball time %d %s to (%.1f %.1f) speed %.2f kicks %d chance %.2f value %.1f chain %zu evaluated %d",
                g.time(), on_ball_kind_name(a.kind), a.target.x(), a.target.y(), a.speed, a.kicks, a.chance,
                c.search.value, c.search.chain.size(), c.search.evaluated);
  c.summary = buf;
  // A weak choice: what it beat, and the nearest opponent as the race saw him.
  if (a.chance < 0.5) {
    for (int k = 0; k < kOnBallKinds; ++k) {
      const auto& kb = c.search.best_by_kind[static_cast<std::size_t>(k)];
      if (kb.chance < 0.0) continue;
      std::snprintf(buf, sizeof buf, " %s %.2f %.1f", on_ball_kind_name(static_cast<OnBallKind>(k)), kb.chance, kb.value);
      c.summary += buf;
    }
    const RacePlayer* near = nullptr;
    for (const auto& p : field.players)
      if (!p.teammate && (!near || geom::dist(p.pos, root.ball) < geom::dist(near->pos, root.ball))) near = &p;
    if (near) {
      std::snprintf(buf, sizeof buf, " nearest opp %d at %.1f region %.1f", near->unum, geom::dist(near->pos, root.ball),
                    near->uncertainty);
      c.summary += buf;
    }
  }
  return c;
}

}  // namespace parallax::tactics
