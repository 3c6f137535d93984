// Convex polygon operations: Sutherland-Hodgman clipping against half-planes, edge-merge
// Minkowski sums, shoelace area and centroid.
#include "geom/polygon.h"

#include <algorithm>
#include <cmath>

namespace parallax::geom {

namespace {
double signed_area2(const std::vector<Vec2>& v) {
  // Relative to the first vertex: exact for small shapes far from the origin.
  double a = 0;
  for (std::size_t i = 1, n = v.size(); i + 1 < n; ++i) a += cross(v[i] - v[0], v[i + 1] - v[0]);
  return a;
}

// Drops repeated vertices so that later edge walks never see zero-length edges.
std::vector<Vec2> dedup(std::vector<Vec2> v) {
  std::vector<Vec2> out;
  out.reserve(v.size());
  for (const auto& p : v) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    if (out.empty() || (p - out.back()).squaredNorm() > 1e-18) out.push_back(p);
  }
  while (out.size() > 1 && (out.front() - out.back()).squaredNorm() <= 1e-18) out.pop_back();
  return out;
}
}  // namespace

ConvexPolygon::ConvexPolygon(std::vector<Vec2> ccw_vertices) : v_(dedup(std::move(ccw_vertices))) {
  if (signed_area2(v_) < 0) std::reverse(v_.begin(), v_.end());
}

ConvexPolygon ConvexPolygon::box(const Vec2& lo, const Vec2& hi) {
  return ConvexPolygon({lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())});
}

ConvexPolygon ConvexPolygon::circle(const Vec2& centre, double radius, int n) {
  n = std::max(n, 3);
  // Circumscribed: the polygon's edges touch the circle, so it contains the disc.
  const double r = radius / std::cos(kPi / n);
  std::vector<Vec2> v;
  v.reserve(n);
  for (int i = 0; i < n; ++i) v.push_back(centre + polar(r, 360.0 * i / n));
  return ConvexPolygon(std::move(v));
}

ConvexPolygon ConvexPolygon::hull(std::vector<Vec2> p) {
  // Andrew's monotone chain.
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p = dedup(std::move(p));
  if (p.size() < 3) return ConvexPolygon(std::move(p));
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return ConvexPolygon(std::move(h));
}

ConvexPolygon ConvexPolygon::sector(const Vec2& origin, double r_min, double r_max,
                                    double dir_lo_deg, double dir_hi_deg) {
  r_min = std::max(0.0, r_min);
  r_max = std::max(r_min, r_max);
  const double half = 0.5 * std::fabs(dir_hi_deg - dir_lo_deg);
  // Push the outer chord out so that it is tangent to the outer arc at the middle direction:
  // the quadrilateral then contains the whole arc. The inner arc bulges inward, so the inner
  // chord is inside the sector's hull already.
  const double r_out = r_max / std::cos(std::min(half, 89.0) * kDeg2Rad);
  return ConvexPolygon({origin + polar(r_min, dir_lo_deg), origin + polar(r_out, dir_lo_deg),
                        origin + polar(r_out, dir_hi_deg), origin + polar(r_min, dir_hi_deg)});
}

double ConvexPolygon::area() const { return v_.size() < 3 ? 0.0 : 0.5 * signed_area2(v_); }

Vec2 ConvexPolygon::centroid() const {
  if (v_.empty()) return Vec2(0, 0);
  Vec2 mean(0, 0);
  for (const auto& p : v_) mean += p;
  mean /= static_cast<double>(v_.size());
  const double a2 = signed_area2(v_);
  if (v_.size() < 3 || a2 < 1e-12) return mean;
  // Relative to the vertex mean, for numerical stability far from the origin.
  Vec2 c(0, 0);
  for (std::size_t i = 0, n = v_.size(); i < n; ++i) {
    const Vec2 a = v_[i] - mean, b = v_[(i + 1) % n] - mean;
    c += (a + b) * cross(a, b);
  }
  return mean + c / (3.0 * a2);
}

bool ConvexPolygon::contains(const Vec2& p, double tol) const {
  if (v_.empty()) return false;
  if (v_.size() == 1) return (p - v_[0]).norm() <= tol;
  for (std::size_t i = 0, n = v_.size(); i < n; ++i) {
    const Vec2 e = v_[(i + 1) % n] - v_[i];
    const double len = e.norm();
    if (len <= 0) continue;
    if (cross(e, p - v_[i]) / len < -tol) return false;
  }
  return true;
}

double ConvexPolygon::radius_from(const Vec2& p) const {
  double r = 0;
  for (const auto& q : v_) r = std::max(r, (q - p).norm());
  return r;
}

ConvexPolygon ConvexPolygon::translated(const Vec2& d) const {
  ConvexPolygon out = *this;
  for (auto& p : out.v_) p += d;
  return out;
}

ConvexPolygon ConvexPolygon::clip_halfplane(const Vec2& n, double c) const {
  ConvexPolygon out;
  const std::size_t m = v_.size();
  if (m == 0) return out;
  out.v_.reserve(m + 2);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& a = v_[i];
    const Vec2& b = v_[(i + 1) % m];
    const double da = n.dot(a) - c, db = n.dot(b) - c;
    if (da <= 0) out.v_.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.v_.push_back(a + (b - a) * (da / (da - db)));
  }
  out.v_ = dedup(std::move(out.v_));
  return out;
}

ConvexPolygon ConvexPolygon::clipped_left_of(const Vec2& a, const Vec2& b) const {
  const Vec2 d = b - a;
  const Vec2 n(d.y(), -d.x());  // points to the right of a->b
  return clip_halfplane(n, n.dot(a));
}

ConvexPolygon ConvexPolygon::intersect(const ConvexPolygon& other) const {
  if (empty() || other.empty()) return ConvexPolygon();
  if (other.size() < 3) {
    // Clip the degenerate one by this polygon instead, which handles points and segments.
    if (size() < 3) {
      ConvexPolygon out;
      for (const auto& p : other.v_)
        if (contains(p, 1e-9)) out.v_.push_back(p);
      return out;
    }
    return other.intersect(*this);
  }
  ConvexPolygon out = *this;
  const std::size_t m = other.v_.size();
  for (std::size_t i = 0; i < m && !out.empty(); ++i)
    out = out.clipped_left_of(other.v_[i], other.v_[(i + 1) % m]);
  return out;
}

ConvexPolygon ConvexPolygon::minkowski(const ConvexPolygon& other) const {
  if (empty() || other.empty()) return ConvexPolygon();
  // Merge the edge sequences, both starting from their lowest (then leftmost) vertex.
  auto lowest = [](const std::vector<Vec2>& v) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if (v[i].y() < v[k].y() || (v[i].y() == v[k].y() && v[i].x() < v[k].x())) k = i;
    return k;
  };
  const auto& a = v_;
  const auto& b = other.v_;
  const std::size_t na = a.size(), nb = b.size();
  if (na < 3 || nb < 3) {
    std::vector<Vec2> sums;
    sums.reserve(na * nb);
    for (const auto& p : a)
      for (const auto& q : b) sums.push_back(p + q);
    return hull(std::move(sums));
  }
  std::size_t i = lowest(a), j = lowest(b);
  std::vector<Vec2> out;
  out.reserve(na + nb);
  std::size_t ia = 0, jb = 0;
  while (ia < na || jb < nb) {
    out.push_back(a[(i + ia) % na] + b[(j + jb) % nb]);
    const Vec2 ea = a[(i + ia + 1) % na] - a[(i + ia) % na];
    const Vec2 eb = b[(j + jb + 1) % nb] - b[(j + jb) % nb];
    const double c = cross(ea, eb);
    if (jb >= nb || (ia < na && c > 0)) ++ia;
    else if (ia >= na || c < 0) ++jb;
    else {
      ++ia;
      ++jb;
    }
  }
  return ConvexPolygon(std::move(out));
}

ConvexPolygon ConvexPolygon::scaled(const Vec2& centre, double factor) const {
  ConvexPolygon out = *this;
  for (auto& p : out.v_) p = centre + (p - centre) * std::max(0.0, factor);
  return out;
}

}  // namespace parallax::geom
