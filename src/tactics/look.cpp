// The view policy's targets; see look.h.
#include "tactics/look.h"

#include <algorithm>
#include <cmath>

namespace parallax::tactics {

namespace {
// Growth of the position error per unseen cycle: a player runs at up to 1.05 m a cycle but
// mostly jogs; a rolling ball drifts with its velocity's error (ball_rand 0.05 of its speed) and
// jumps when a player can kick it (up to 2.7 m a cycle).
constexpr double kPlayerGrowth = 0.35;
constexpr double kBallGrowth = 0.1, kBallSpeedGrowth = 0.06, kBallKickGrowth = 0.8;
constexpr double kKickReach = 1.8;  // a player this near the ball may kick it before we look again

double gauss(double d, double s) { return std::exp(-d * d / (2.0 * s * s)); }
}  // namespace

std::vector<ViewTarget> view_targets(const world::WorldModel& wm, const LookNeeds& needs) {
  std::vector<ViewTarget> out;
  const Vec2 me = wm.self().pos;
  const auto& ball = wm.ball();
  const bool ball_known = ball_tracked(wm);
  const Vec2 bp = ball_known ? ball.pos : me;
  const Vec2 our_goal(-52.5, 0.0);
  // Another player at the ball, who may kick it before we look again (our own kick we know of).
  bool kickable_near = false;
  for (const auto* list : {&wm.teammates(), &wm.opponents()})
    for (const auto& p : *list)
      if (p.age <= 5 && !(p.teammate && p.unum == wm.game().unum()) && geom::dist(p.pos, bp) < kKickReach)
        kickable_near = true;

  if (ball_known) {
    ViewTarget t;
    t.ball = true;
    t.required = true;  // what every behaviour acts on: in every see unless it is sensed anyway
    t.pos = ball.pos;
    t.vel = ball.vel;
    t.sigma = ball.pos_sigma + 0.1 * ball.info_age();
    t.growth = kBallGrowth + kBallSpeedGrowth * ball.vel.norm() + (kickable_near ? kBallKickGrowth : 0.0);
    // Not `contested` (docs/perception.md): keeping a ball at a player's feet in the cone
    // (vp4-vp6) cost the head its looks at the others and went with 19.1 goals against over 14
    // matches (16.8 before).
    // Always the most needed; twice that within 20 m, where we may have to act on it.
    t.weight = 8.0 * (1.0 + gauss(geom::dist(ball.pos, me), 20.0));
    if (needs.goalie_guard) t.weight *= 3.0;
    out.push_back(t);
  }
  const bool defending = ball_known && bp.x() < 10.0 && !needs.we_attack;
  for (std::size_t i = 0; i < wm.opponents().size(); ++i) {
    const auto& o = wm.opponents()[i];
    ViewTarget t;
    t.pos = o.pos;
    t.vel = o.vel;
    t.sigma = o.pos_sigma;
    t.growth = kPlayerGrowth;
    // Near the ball: the next holder, presser or interceptor; near our goal while we defend;
    // the one we mark (his position decides the marking).
    double w = 0.4 + (ball_known ? 2.5 * gauss(geom::dist(o.pos, bp), 12.0) : 0.0);
    if (defending && geom::dist(o.pos, our_goal) < 30.0) w += 1.5;
    if (static_cast<int>(i) == needs.mark_opponent) w += 3.0;
    if (geom::dist(o.pos, me) > 45.0) w *= 0.3;  // too far to read his number; he matters less
    t.weight = w;
    out.push_back(t);
  }
  for (const auto& m : wm.teammates()) {
    if (m.unum == wm.game().unum()) continue;
    ViewTarget t;
    t.pos = m.pos;
    t.vel = m.vel;
    t.sigma = m.pos_sigma;
    t.growth = kPlayerGrowth;
    // Our receivers when we have the ball: those near it and ahead of it most.
    double w = 0.3;
    if (needs.we_attack && ball_known) w += 1.5 * gauss(geom::dist(m.pos, bp), 20.0) * (m.pos.x() > bp.x() - 3.0 ? 1.5 : 1.0);
    if (geom::dist(m.pos, me) > 45.0) w *= 0.3;
    t.weight = w;
    out.push_back(t);
  }
  return out;
}

}  // namespace parallax::tactics
