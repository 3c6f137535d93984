// Support positions; see support.h.
#include "tactics/support.h"

#include <algorithm>
#include <cmath>

namespace parallax::tactics {

namespace {
constexpr double kSearchRadius = 6.0;  // candidate spots this far around the pushed spot
constexpr double kLaneClear = 4.0;     // an opponent nearer the lane than this blocks it (at 10 m)
constexpr double kMateRoom = 6.0;      // a teammate nearer than this crowds the spot
constexpr double kKeepBonus = 1.5;     // last cycle's spot is worth this much more
}  // namespace

double support_room(Role role) { return role == Role::kForward ? 3.0 : 5.0; }

double support_push(Role role) {
  switch (role) {
    case Role::kForward: return 10.0;
    case Role::kMidfielder: return 7.0;
    case Role::kDefender: return 4.0;
    case Role::kGoalie:
    case Role::kUnknown: return 0.0;
  }
  return 0.0;
}

double support_score(const Vec2& spot, const Vec2& anchor, const SupportScene& scene) {
  const Vec2& ball = scene.ball;
  double score = 0.3 * (spot.x() - anchor.x()) - 0.4 * geom::dist(spot, anchor);
  for (const Vec2& m : scene.teammates) {
    const double d = geom::dist(m, spot);
    if (d < kMateRoom) score -= 1.0 * (kMateRoom - d);
  }
  const Vec2 lane = spot - ball;
  const double len = lane.norm();
  for (const Vec2& o : scene.opponents) {
    const double d = geom::dist(o, spot);
    if (d < scene.room) score -= 2.0 * (scene.room - d);
    if (len < 1.0) continue;
    const Vec2 rel = o - ball;
    const double along = rel.dot(lane) / (len * len);
    if (along <= 0.0 || along >= 1.0) continue;
    // The lane must be wider the farther the ball travels before it gets there.
    const double off = (rel - along * lane).norm();
    const double need = kLaneClear * along * len / 10.0 + 0.5;
    if (off < need) score -= 3.0 * (need - off);
  }
  return score;
}

Vec2 support_position(const Vec2& formation_spot, Role role, double offside_x, const SupportScene& scene_in,
                      const std::optional<Vec2>& previous) {
  SupportScene scene = scene_in;
  scene.room = support_room(role);
  const double max_x = std::max(offside_x - 1.0, -50.0);
  Vec2 anchor = formation_spot;
  anchor.x() = std::min(anchor.x() + support_push(role), max_x);
  Vec2 best = anchor;
  double best_score = support_score(anchor, anchor, scene);
  if (previous) {
    const Vec2 kept(std::min(previous->x(), max_x), previous->y());
    // Only while it is still near the pushed spot (the ball moves it on).
    if (geom::dist(kept, anchor) <= kSearchRadius + 1.0) {
      const double s = support_score(kept, anchor, scene) + kKeepBonus;
      if (s > best_score) {
        best_score = s;
        best = kept;
      }
    }
  }
  for (int ring = 1; ring <= 2; ++ring) {
    const double r = kSearchRadius * ring / 2.0;
    for (int k = 0; k < 8; ++k) {
      Vec2 c = anchor + geom::polar(r, 45.0 * k);
      c.x() = std::clamp(c.x(), -50.0, max_x);
      c.y() = std::clamp(c.y(), -32.0, 32.0);
      const double s = support_score(c, anchor, scene);
      if (s > best_score) {
        best_score = s;
        best = c;
      }
    }
  }
  return best;
}

}  // namespace parallax::tactics
