// The on-ball scan; see look.h.
#include "tactics/look.h"

#include <algorithm>
#include <cmath>

#include "geom/angle.h"

namespace parallax::tactics {

double scan_neck_angle(const Vec2& self, double body_next, const std::vector<Seen>& players,
                       double half_view, double max_neck) {
  double best = 0.0, best_score = -1.0;
  for (double neck = -max_neck; neck <= max_neck + 1e-9; neck += 15.0) {
    const double head = body_next + neck;
    double score = 0.0;
    for (const Seen& p : players) {
      const Vec2 rel = p.pos - self;
      const double d = rel.norm();
      if (d > 40.0 || d < 0.1) continue;
      if (std::fabs(geom::angle_diff_deg(geom::dir_deg(rel), head)) > half_view) continue;
      const double ahead = 1.0 + 0.5 * std::max(0.0, rel.x() / d);
      score += ahead * std::min(p.age, 20);
    }
    // Ties: the smaller neck turn.
    if (score > best_score + 1e-9 || (std::fabs(score - best_score) <= 1e-9 && std::fabs(neck) < std::fabs(best))) {
      best_score = score;
      best = neck;
    }
  }
  return best;
}

}  // namespace parallax::tactics
