// The field evaluation; see field_value.h.
#include "tactics/field_value.h"

#include <algorithm>
#include <cmath>

namespace parallax::tactics {

double FieldValue::value(const Vec2& p) {
  const double d2 = (p - Vec2(52.5, 0.0)).squaredNorm();
  const double zone = kShotZone * std::exp(-d2 / (2.0 * kShotZoneSigma * kShotZoneSigma));
  return p.x() + zone - kWing * std::max(0.0, std::fabs(p.y()) - 22.0);
}

}  // namespace parallax::tactics
