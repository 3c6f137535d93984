// Angles in degrees, the unit every rcssserver message uses; positive turns towards +y.
#pragma once

#include <cmath>

namespace parallax::geom {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg2Rad = kPi / 180.0;
constexpr double kRad2Deg = 180.0 / kPi;

// Normalises to (-180, 180], the range the server prints.
inline double normalize_deg(double a) {
  if (!std::isfinite(a)) return 0.0;
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

// Signed smallest difference a - b, in (-180, 180].
inline double angle_diff_deg(double a, double b) { return normalize_deg(a - b); }

}  // namespace parallax::geom
