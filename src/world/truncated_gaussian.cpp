// The quantisation likelihood is an indicator of the sighting region, so the posterior is the
// prior cut to the region; a small grid integrates it well because the region is small.
#include "world/truncated_gaussian.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace parallax::world {

Moments truncated_moments(const geom::ConvexPolygon& region, const geom::Vec2& mu,
                          const Eigen::Matrix2d& cov, double axis_deg, bool uniform, int n_along,
                          int n_across) {
  Moments out;
  if (region.empty()) return out;
  const geom::Vec2 u = geom::polar(1.0, axis_deg), n(-u.y(), u.x());
  // Bounding box of the region in the (u, n) frame.
  double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
  for (const auto& p : region.vertices()) {
    a0 = std::min(a0, u.dot(p)), a1 = std::max(a1, u.dot(p));
    b0 = std::min(b0, n.dot(p)), b1 = std::max(b1, n.dot(p));
  }
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  if (!uniform) {
    const double det = cov.determinant();
    if (!(det > 1e-16) || !std::isfinite(det)) {
      uniform = true;
    } else {
      info = cov.inverse();
      // Cut the box to +-5 sigma of the prior so that the grid resolves a narrow prior.
      const double su = std::sqrt(std::max(0.0, u.dot(cov * u))), sn = std::sqrt(std::max(0.0, n.dot(cov * n)));
      a0 = std::max(a0, u.dot(mu) - 5 * su), a1 = std::min(a1, u.dot(mu) + 5 * su);
      b0 = std::max(b0, n.dot(mu) - 5 * sn), b1 = std::min(b1, n.dot(mu) + 5 * sn);
      if (a0 > a1 || b0 > b1) return out;
    }
  }
  if (region.size() < 3) {
    // A point or a segment: its own vertex mean.
    out.ok = true;
    out.mean = region.centroid();
    out.cov = Eigen::Matrix2d::Identity() * 1e-6;
    out.log_mass = 0;
    return out;
  }
  const double da = (a1 - a0) / n_along, db = (b1 - b0) / n_across;
  double wsum = 0, max_lw = -1e300;
  geom::Vec2 m(0, 0);
  Eigen::Matrix2d s2 = Eigen::Matrix2d::Zero();
  // Log-weights first so that a far prior does not underflow to zero everywhere.
  double lw[64 * 64];
  geom::Vec2 pts[64 * 64];
  int count = 0;
  n_along = std::min(n_along, 64), n_across = std::min(n_across, 64);
  for (int i = 0; i < n_along; ++i) {
    for (int j = 0; j < n_across; ++j) {
      const geom::Vec2 p = u * (a0 + (i + 0.5) * da) + n * (b0 + (j + 0.5) * db);
      if (!region.contains(p, 1e-9)) continue;
      const geom::Vec2 e = p - mu;
      const double l = uniform ? 0.0 : -0.5 * e.dot(info * e);
      pts[count] = p;
      lw[count++] = l;
      max_lw = std::max(max_lw, l);
    }
  }
  if (count == 0) {
    // Thinner than one cell: fall back to the region's centroid if the prior allows it.
    const geom::Vec2 c = region.centroid();
    const geom::Vec2 e = c - mu;
    out.log_mass = uniform ? 0.0 : -0.5 * e.dot(info * e);
    out.ok = uniform || out.log_mass > -12.5;
    out.mean = c;
    out.cov = Eigen::Matrix2d::Identity() * std::max(1e-6, std::max(da * da, db * db) / 12);
    return out;
  }
  for (int k = 0; k < count; ++k) {
    const double w = std::exp(lw[k] - max_lw);
    wsum += w;
    m += w * pts[k];
  }
  m /= wsum;
  for (int k = 0; k < count; ++k) {
    const double w = std::exp(lw[k] - max_lw);
    const geom::Vec2 e = pts[k] - m;
    s2 += w * e * e.transpose();
  }
  s2 /= wsum;
  // Cell size adds the variance of a uniform cell.
  s2 += (u * u.transpose()) * (da * da / 12) + (n * n.transpose()) * (db * db / 12);
  out.ok = uniform || max_lw > -12.5;  // beyond 5 sigma the prior has no mass there
  out.mean = m;
  out.cov = s2;
  out.log_mass = max_lw + std::log(wsum * da * db);
  return out;
}

}  // namespace parallax::world
