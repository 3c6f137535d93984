// Convex polygons as small value types: the regions the denoiser intersects (sightings), grows
// (Minkowski sums with reach shapes) and summarises (area, centroid).
#pragma once

#include <vector>

#include "geom/vec2.h"

namespace parallax::geom {

// A convex polygon with counter-clockwise vertices (positive area). Empty when it has no vertices;
// degenerate shapes (a point, a segment) are allowed and have zero area.
class ConvexPolygon {
 public:
  ConvexPolygon() = default;
  // The vertices must already be convex; they are reordered counter-clockwise if needed.
  explicit ConvexPolygon(std::vector<Vec2> ccw_vertices);

  // Axis-aligned box, regular n-gon circumscribing a circle, and the convex hull of points.
  static ConvexPolygon box(const Vec2& lo, const Vec2& hi);
  static ConvexPolygon circle(const Vec2& centre, double radius, int n = 16);
  static ConvexPolygon hull(std::vector<Vec2> points);
  // The smallest four-corner convex superset of the annular sector around `origin` with
  // radius in [r_min, r_max] and direction in [dir_lo, dir_hi] degrees (span below 180).
  static ConvexPolygon sector(const Vec2& origin, double r_min, double r_max, double dir_lo_deg,
                              double dir_hi_deg);

  const std::vector<Vec2>& vertices() const { return v_; }
  bool empty() const { return v_.empty(); }
  std::size_t size() const { return v_.size(); }

  double area() const;
  // Area centroid; the mean of the vertices for degenerate (zero-area) shapes.
  Vec2 centroid() const;
  bool contains(const Vec2& p, double tol = 1e-9) const;
  // Largest distance from `p` to a vertex (how far the region reaches from p).
  double radius_from(const Vec2& p) const;

  ConvexPolygon translated(const Vec2& d) const;
  // The part on the left of the directed line a->b (dot(n, p) <= c form is clip_halfplane).
  ConvexPolygon clipped_left_of(const Vec2& a, const Vec2& b) const;
  // Keep points with n.dot(p) <= c.
  ConvexPolygon clip_halfplane(const Vec2& n, double c) const;
  ConvexPolygon intersect(const ConvexPolygon& other) const;
  // Minkowski sum of two convex polygons.
  ConvexPolygon minkowski(const ConvexPolygon& other) const;
  // Scales about `centre` (factor >= 0).
  ConvexPolygon scaled(const Vec2& centre, double factor) const;

 private:
  std::vector<Vec2> v_;
};

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace parallax::geom
