#include "tactics/penalty.h"

#include <algorithm>
#include <cmath>

#include "physics/ball_model.h"
#include "skills/intercept.h"
#include "tactics/actions.h"
#include "tactics/goalie_geometry.h"
#include "tactics/skill_bridge.h"

namespace parallax::tactics {

using rcss::PlayModeKind;
namespace cmd = rcss::cmd;

namespace {
constexpr int kOrder[11] = {10, 9, 11, 7, 8, 6, 2, 3, 4, 5, 1};
// The shot aims this far from the goal centre (posts at 7.01), on the side away from the goalie.
constexpr double kAimY = 5.6;
}  // namespace

int penalty_taker(int n) { return kOrder[(std::max(n, 1) - 1) % 11]; }

double penalty_goal_x(const world::WorldModel& wm) { return wm.ball().pos.x() >= 0.0 ? 52.5 : -52.5; }

Vec2 penalty_circle_spot(int unum) { return geom::polar(5.0, 36.0 * unum); }

std::optional<rcss::Command> penalty_play(const world::WorldModel& wm, bool our_kick, int taker) {
  const auto& g = wm.game();
  const auto kind = g.play_mode().kind;
  const double gx = penalty_goal_x(wm);
  const double sign = gx > 0.0 ? 1.0 : -1.0;
  const Vec2 ball = wm.ball().pos;
  const Vec2 goal(gx, 0.0);
  const bool between = kind == PlayModeKind::kPenaltyMiss || kind == PlayModeKind::kPenaltyScore;

  if (g.goalie()) {
    if (our_kick || between) {
      // Out of the way: by the other goal's line, wide of its penalty area.
      const Vec2 spot(-sign * 51.5, 25.0);
      if (auto c = go_to(wm, spot, 0.8, 100.0)) return c;
      return face(wm, Vec2::Zero());
    }
    // Defending: on the line between the posts until the kick; then catch it or cut it off.
    if (kind != PlayModeKind::kPenaltyTaken) {
      if (auto c = go_to(wm, Vec2(gx - sign * 0.8, 0.0), 0.5, 100.0)) return c;
      return face(wm, ball);
    }
    const auto& sp = g.server();
    // A catch outside the shoot-out goal's penalty area is a foul (a goal): there he kicks it
    // away to the side instead.
    const bool in_area = std::fabs(ball.x()) > 36.0 + 0.5 && std::fabs(ball.y()) < 20.16 - 0.5;
    if (wm.ball().age <= 1 && in_area) {
      const CatchChance c = best_catch(sp, g.self_type(), wm.self().pos, wm.self().body, ball);
      if (c.probability > 0.3) return cmd::catch_ball(c.dir);
    }
    if (wm.ball_kickable()) return kick_to(wm, Vec2(gx - sign * 20.0, ball.y() >= 0.0 ? 34.0 : -34.0), sp.ball_speed_max);
    // A moving shot: the intercept skill puts him on its path. A ball being dribbled in: stand
    // on its line to the goal centre, a third of the way out (narrowing the angle).
    if (wm.ball().vel.norm() > 1.0) {
      if (auto c = skills::intercept(make_skill_context(wm))) return c;
    }
    const double out = std::clamp(geom::dist(ball, goal) / 3.0, 0.8, 6.0);
    const Vec2 spot = goal + (ball - goal).normalized() * out;
    if (auto c = go_to(wm, spot, 0.4, 100.0)) return c;
    return face(wm, ball);
  }

  if (!our_kick || between || g.unum() != taker) {
    if (auto c = go_to(wm, penalty_circle_spot(g.unum()), 1.0, 80.0)) return c;
    return face(wm, ball);
  }
  // Our taker: behind the ball at setup; then at the goal's far corner from their goalie.
  if (kind == PlayModeKind::kPenaltySetup) {
    const Vec2 behind = ball - (goal - ball).normalized() * 0.6;
    if (auto c = go_to(wm, behind, 0.3, 100.0)) return c;
    return face(wm, goal);
  }
  if (wm.ball_kickable()) {
    double keeper_y = 0.0;
    for (const auto& o : wm.opponents())
      if (o.goalie && o.age < 10) keeper_y = o.pos.y();
    const Vec2 aim(gx, keeper_y > 0.0 ? -kAimY : kAimY);
    return kick_to(wm, aim, g.server().ball_speed_max);
  }
  if (auto c = skills::intercept(make_skill_context(wm))) return c;
  return face(wm, ball);
}

}  // namespace parallax::tactics
