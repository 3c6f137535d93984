// 2-D points and vectors on the pitch: Eigen's vector plus the polar helpers soccer code needs.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "geom/angle.h"

namespace parallax::geom {

using Vec2 = Eigen::Vector2d;

inline Vec2 polar(double length, double dir_deg) {
  return Vec2(length * std::cos(dir_deg * kDeg2Rad), length * std::sin(dir_deg * kDeg2Rad));
}

// Direction of v in degrees; 0 for the zero vector.
inline double dir_deg(const Vec2& v) {
  if (v.x() == 0.0 && v.y() == 0.0) return 0.0;
  return std::atan2(v.y(), v.x()) * kRad2Deg;
}

inline double dist(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

// The point of the segment a-b nearest to p (a itself for a degenerate segment).
inline Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 1e-12) return a;
  const double u = (p - a).dot(ab) / len2;
  return a + (u < 0.0 ? 0.0 : u > 1.0 ? 1.0 : u) * ab;
}

// v rotated by a degrees (positive towards +y).
inline Vec2 rotate(const Vec2& v, double a_deg) {
  const double c = std::cos(a_deg * kDeg2Rad), s = std::sin(a_deg * kDeg2Rad);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace parallax::geom
