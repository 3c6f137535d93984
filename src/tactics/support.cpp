// Support positions; see support.h.
#include "tactics/support.h"

#include <algorithm>
#include <cmath>

namespace parallax::tactics {

namespace {
constexpr double kSearchRadius = 6.0;  // candidate spots this far around the pushed spot
constexpr double kLaneClear = 4.0;     // an opponent nearer the lane than this blocks it (at 10 m)
constexpr double kRoom = 5.0;          // an opponent nearer than this marks the spot
}  // namespace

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

double support_score(const Vec2& spot, const Vec2& anchor, const Vec2& ball, const std::vector<Vec2>& opponents) {
  double score = 0.3 * (spot.x() - anchor.x()) - 0.4 * geom::dist(spot, anchor);
  const Vec2 lane = spot - ball;
  const double len = lane.norm();
  for (const Vec2& o : opponents) {
    const double d = geom::dist(o, spot);
    if (d < kRoom) score -= 2.0 * (kRoom - d);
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

Vec2 support_position(const Vec2& formation_spot, Role role, const Vec2& ball, double offside_x,
                      const std::vector<Vec2>& opponents) {
  const double max_x = std::max(offside_x - 1.0, -50.0);
  Vec2 anchor = formation_spot;
  anchor.x() = std::min(anchor.x() + support_push(role), max_x);
  Vec2 best = anchor;
  double best_score = support_score(anchor, anchor, ball, opponents);
  for (int ring = 1; ring <= 2; ++ring) {
    const double r = kSearchRadius * ring / 2.0;
    for (int k = 0; k < 8; ++k) {
      Vec2 c = anchor + geom::polar(r, 45.0 * k);
      c.x() = std::clamp(c.x(), -50.0, max_x);
      c.y() = std::clamp(c.y(), -32.0, 32.0);
      const double s = support_score(c, anchor, ball, opponents);
      if (s > best_score) {
        best_score = s;
        best = c;
      }
    }
  }
  return best;
}

}  // namespace parallax::tactics
