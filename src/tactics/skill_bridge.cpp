#include "tactics/skill_bridge.h"

#include <algorithm>

namespace parallax::tactics {

const rcss::PlayerType& opponent_type(const world::WorldModel& wm, int unum) {
  const auto& g = wm.game();
  const int id = g.their_type_id(unum);
  if (id >= 0) return g.player_type(id);
  // Returns the GameState's own object, which outlives this cycle's intercept rows.
  const rcss::PlayerType* best = &g.player_type(0);
  for (int i = 1; i < g.player_params().player_types; ++i)
    if (physics::faster_type(g.server(), g.player_type(i), *best)) best = &g.player_type(i);
  return *best;
}

namespace {

physics::PlayerState state_of(const world::PlayerState& p) {
  physics::PlayerState s;
  s.pos = p.pos;
  s.vel = p.vel;
  s.body = p.body.value_or(geom::dir_deg(p.vel));
  return s;
}

}  // namespace

physics::PlayerState self_state(const world::WorldModel& wm) {
  const auto& me = wm.self();
  physics::PlayerState self;
  self.pos = me.pos;
  self.vel = me.vel;
  self.body = me.body;
  self.neck = me.neck;
  self.stamina = me.stamina;
  self.effort = me.effort;
  self.recovery = me.recovery;
  self.capacity = me.capacity;
  return self;
}

skills::SkillContext make_skill_context(const world::WorldModel& wm) {
  const auto& g = wm.game();
  const physics::PlayerState self = self_state(wm);
  physics::BallState ball{wm.ball().pos, wm.ball().vel};
  std::vector<skills::Opponent> opps;
  for (const auto& o : wm.opponents()) {
    if (o.age > 5) continue;
    opps.push_back({o.pos, opponent_type(wm, o.unum).kickable_area(g.server())});
  }
  const int half = g.server().half_time_cycles();
  const int left = half > 0 ? half - (g.time() % half) : 3000;
  return skills::SkillContext{g.server(), g.self_type(), self, ball, std::move(opps), left};
}

std::vector<physics::InterceptPlayer> intercept_players(const world::WorldModel& wm, int max_age) {
  const auto& g = wm.game();
  std::vector<physics::InterceptPlayer> rows;
  const auto ctx = make_skill_context(wm);
  physics::InterceptPlayer self;
  self.state = ctx.self;
  self.type = &g.self_type();
  self.teammate = true;
  self.self = true;
  self.unum = g.unum();
  rows.push_back(self);
  for (const auto& t : wm.teammates()) {
    if (t.age > max_age) continue;
    physics::InterceptPlayer r;
    r.state = state_of(t);
    r.type = &g.player_type(g.our_type_id(t.unum));
    r.teammate = true;
    r.unum = t.unum;
    rows.push_back(r);
  }
  for (const auto& o : wm.opponents()) {
    if (o.age > max_age) continue;
    physics::InterceptPlayer r;
    r.state = state_of(o);
    r.type = &opponent_type(wm, o.unum);
    r.unum = o.unum;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace parallax::tactics
