#include "geom/delaunay.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "geom/polygon.h"

namespace parallax::geom {

namespace {

double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

// True when d lies strictly inside the circumcircle of the counter-clockwise triangle a, b, c.
bool in_circumcircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) -
                     (bdx * bdx + bdy * bdy) * (adx * cdy - cdx * ady) +
                     (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  // A relative tolerance keeps cocircular points (a regular grid of samples) from making
  // cavities that are not star-shaped: such a point counts as outside.
  const double scale = (adx * adx + ady * ady) * (bdx * bdx + bdy * bdy + cdx * cdx + cdy * cdy) + 1.0;
  return det > 1e-12 * scale;
}

}  // namespace

Delaunay::Delaunay(std::vector<Vec2> points) : points_(std::move(points)) {
  const int n = static_cast<int>(points_.size());
  std::vector<int> used;
  for (int i = 0; i < n; ++i) {
    bool dup = false;
    for (int j : used) dup = dup || (points_[static_cast<std::size_t>(i)] - points_[static_cast<std::size_t>(j)]).norm() < 1e-6;
    if (!dup) used.push_back(i);
  }
  if (used.size() < 3) return;
  // The super-triangle: far enough that its vertices lie outside every circumcircle that matters.
  Vec2 lo = points_[static_cast<std::size_t>(used[0])], hi = lo;
  for (int i : used) {
    lo = lo.cwiseMin(points_[static_cast<std::size_t>(i)]);
    hi = hi.cwiseMax(points_[static_cast<std::size_t>(i)]);
  }
  const Vec2 mid = (lo + hi) / 2.0;
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1.0}) * 1000.0;
  std::vector<Vec2> pts = points_;
  pts.push_back(mid + Vec2(-span, -span));
  pts.push_back(mid + Vec2(span, -span));
  pts.push_back(mid + Vec2(0.0, span));
  const int s0 = n, s1 = n + 1, s2 = n + 2;
  std::vector<Triangle> tris{{s0, s1, s2}};
  for (int p : used) {
    const Vec2& d = pts[static_cast<std::size_t>(p)];
    std::vector<Triangle> keep;
    std::map<std::pair<int, int>, int> edges;  // boundary of the cavity: edge -> times seen
    for (const Triangle& t : tris) {
      const Vec2 &a = pts[static_cast<std::size_t>(t[0])], &b = pts[static_cast<std::size_t>(t[1])],
                 &c = pts[static_cast<std::size_t>(t[2])];
      if (!in_circumcircle(a, b, c, d)) {
        keep.push_back(t);
        continue;
      }
      for (int e = 0; e < 3; ++e) {
        const int u = t[static_cast<std::size_t>(e)], v = t[static_cast<std::size_t>((e + 1) % 3)];
        ++edges[{std::min(u, v), std::max(u, v)}];
      }
    }
    // Re-triangulate the cavity: every edge used once, joined to the new point, kept
    // counter-clockwise. The edge's direction is taken from the removed triangle.
    for (const Triangle& t : tris) {
      const Vec2 &a = pts[static_cast<std::size_t>(t[0])], &b = pts[static_cast<std::size_t>(t[1])],
                 &c = pts[static_cast<std::size_t>(t[2])];
      if (!in_circumcircle(a, b, c, d)) continue;
      for (int e = 0; e < 3; ++e) {
        const int u = t[static_cast<std::size_t>(e)], v = t[static_cast<std::size_t>((e + 1) % 3)];
        if (edges[{std::min(u, v), std::max(u, v)}] != 1) continue;
        if (orient(pts[static_cast<std::size_t>(u)], pts[static_cast<std::size_t>(v)], d) > 0.0) keep.push_back({u, v, p});
      }
    }
    tris = std::move(keep);
  }
  for (const Triangle& t : tris)
    if (t[0] < n && t[1] < n && t[2] < n) triangles_.push_back(t);
  std::map<std::pair<int, int>, int> count;
  for (const Triangle& t : triangles_)
    for (int e = 0; e < 3; ++e) {
      const int u = t[static_cast<std::size_t>(e)], v = t[static_cast<std::size_t>((e + 1) % 3)];
      ++count[{std::min(u, v), std::max(u, v)}];
    }
  for (const auto& [e, k] : count)
    if (k == 1) hull_edges_.push_back({e.first, e.second});
  if (triangles_.empty()) {  // all on one line: its segments are the "hull"
    std::vector<int> order = used;
    const Vec2 dir = pts[static_cast<std::size_t>(used.back())] - pts[static_cast<std::size_t>(used.front())];
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return pts[static_cast<std::size_t>(a)].dot(dir) < pts[static_cast<std::size_t>(b)].dot(dir);
    });
    for (std::size_t i = 1; i < order.size(); ++i) hull_edges_.push_back({order[i - 1], order[i]});
  }
}

Delaunay::Weights Delaunay::locate(const Vec2& p) const {
  Weights w;
  for (const Triangle& t : triangles_) {
    const Vec2 &a = points_[static_cast<std::size_t>(t[0])], &b = points_[static_cast<std::size_t>(t[1])],
               &c = points_[static_cast<std::size_t>(t[2])];
    const double area = orient(a, b, c);
    const double wa = orient(p, b, c) / area, wb = orient(a, p, c) / area, wc = orient(a, b, p) / area;
    const double eps = -1e-9;
    if (wa >= eps && wb >= eps && wc >= eps) {
      w.index = t;
      w.weight = {wa, wb, wc};
      return w;
    }
  }
  // Outside: the nearest point of the boundary.
  double best = 1e300;
  for (const auto& e : hull_edges_) {
    const Vec2 &a = points_[static_cast<std::size_t>(e[0])], &b = points_[static_cast<std::size_t>(e[1])];
    const Vec2 q = closest_on_segment(p, a, b);
    const double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      const double len = (b - a).norm();
      const double u = len > 0.0 ? (q - a).norm() / len : 0.0;
      w = Weights{};
      w.index = {e[0], e[1], -1};
      w.weight = {1.0 - u, u, 0.0};
    }
  }
  if (hull_edges_.empty()) {  // one usable point
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d = (points_[i] - p).squaredNorm();
      if (d < best) {
        best = d;
        w = Weights{};
        w.index[0] = static_cast<int>(i);
        w.weight[0] = 1.0;
      }
    }
  }
  return w;
}

}  // namespace parallax::geom
