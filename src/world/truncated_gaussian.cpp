// The quantisation likelihood is an indicator of the sighting region, so the posterior is the
// prior cut to the region; a small grid integrates it well because the region is small. A
// gaussian_see likelihood weights the grid as well, and a second pass zooms in on its mass.
#include "world/truncated_gaussian.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace parallax::world {

namespace {

struct Box {
  double a0, a1, b0, b1;  // along / across the axis
};

Moments integrate(const geom::ConvexPolygon& region, const geom::Vec2& u, const geom::Vec2& n,
                  const Box& box, const geom::Vec2& mu, const Eigen::Matrix2d& info, bool uniform,
                  const LogLikelihood* log_lik, int n_along, int n_across) {
  Moments out;
  const double da = (box.a1 - box.a0) / n_along, db = (box.b1 - box.b0) / n_across;
  double wsum = 0, max_lw = -1e300, max_prior = -1e300;
  geom::Vec2 m(0, 0);
  Eigen::Matrix2d s2 = Eigen::Matrix2d::Zero();
  // Log-weights first so that a far prior does not underflow to zero everywhere.
  double lw[64 * 64];
  geom::Vec2 pts[64 * 64];
  int count = 0;
  for (int i = 0; i < n_along; ++i) {
    for (int j = 0; j < n_across; ++j) {
      const geom::Vec2 p = u * (box.a0 + (i + 0.5) * da) + n * (box.b0 + (j + 0.5) * db);
      if (!region.contains(p, 1e-9)) continue;
      const geom::Vec2 e = p - mu;
      const double prior = uniform ? 0.0 : -0.5 * e.dot(info * e);
      const double l = prior + (log_lik ? (*log_lik)(p) : 0.0);
      if (!std::isfinite(l)) continue;
      pts[count] = p;
      lw[count++] = l;
      max_lw = std::max(max_lw, l);
      max_prior = std::max(max_prior, prior);
    }
  }
  if (count == 0) {
    // Thinner than one cell: fall back to the region's centroid if the prior allows it.
    const geom::Vec2 c = region.centroid();
    const geom::Vec2 e = c - mu;
    const double prior = uniform ? 0.0 : -0.5 * e.dot(info * e);
    const double l = prior + (log_lik ? (*log_lik)(c) : 0.0);
    out.log_mass = std::isfinite(l) ? l : -1e300;
    out.ok = std::isfinite(l) && (uniform || prior > -12.5);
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
  out.ok = uniform || max_prior > -12.5;  // beyond 5 sigma the prior has no mass there
  out.mean = m;
  out.cov = s2;
  out.log_mass = max_lw + std::log(wsum * da * db);
  return out;
}

}  // namespace

Moments truncated_moments(const geom::ConvexPolygon& region, const geom::Vec2& mu,
                          const Eigen::Matrix2d& cov, double axis_deg, bool uniform, int n_along,
                          int n_across) {
  return truncated_moments(region, mu, cov, axis_deg, uniform, nullptr, n_along, n_across);
}

Moments truncated_moments(const geom::ConvexPolygon& region, const geom::Vec2& mu,
                          const Eigen::Matrix2d& cov, double axis_deg, bool uniform,
                          const LogLikelihood* log_lik, int n_along, int n_across) {
  Moments out;
  if (region.empty()) return out;
  if (log_lik && !*log_lik) log_lik = nullptr;
  const geom::Vec2 u = geom::polar(1.0, axis_deg), n(-u.y(), u.x());
  // Bounding box of the region in the (u, n) frame.
  Box box{1e300, -1e300, 1e300, -1e300};
  for (const auto& p : region.vertices()) {
    box.a0 = std::min(box.a0, u.dot(p)), box.a1 = std::max(box.a1, u.dot(p));
    box.b0 = std::min(box.b0, n.dot(p)), box.b1 = std::max(box.b1, n.dot(p));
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
      box.a0 = std::max(box.a0, u.dot(mu) - 5 * su), box.a1 = std::min(box.a1, u.dot(mu) + 5 * su);
      box.b0 = std::max(box.b0, n.dot(mu) - 5 * sn), box.b1 = std::min(box.b1, n.dot(mu) + 5 * sn);
      if (box.a0 > box.a1 || box.b0 > box.b1) return out;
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
  n_along = std::clamp(n_along, 1, 64), n_across = std::clamp(n_across, 1, 64);
  out = integrate(region, u, n, box, mu, info, uniform, log_lik, n_along, n_across);
  if (!log_lik || !out.ok) return out;
  // A likelihood can be much narrower than the box (many flags, or a prior that is wide along the
  // band): integrate again over +-5 sigma of the last pass's posterior while that zooms in clearly.
  for (int pass = 0; pass < 3; ++pass) {
    const double su = std::sqrt(std::max(0.0, u.dot(out.cov * u)));
    const double sn = std::sqrt(std::max(0.0, n.dot(out.cov * n)));
    const double cu = u.dot(out.mean), cn = n.dot(out.mean);
    const Box zoom{std::max(box.a0, cu - 5 * su), std::min(box.a1, cu + 5 * su),
                   std::max(box.b0, cn - 5 * sn), std::min(box.b1, cn + 5 * sn)};
    if (!(zoom.a0 < zoom.a1 && zoom.b0 < zoom.b1)) break;
    if (zoom.a1 - zoom.a0 > 0.6 * (box.a1 - box.a0) && zoom.b1 - zoom.b0 > 0.6 * (box.b1 - box.b0)) break;
    const Moments fine = integrate(region, u, n, zoom, mu, info, uniform, log_lik, n_along, n_across);
    if (!fine.ok) break;
    // The zoomed box holds all but a negligible part of the mass, so its log-mass stands for the
    // region's (the self localiser compares it across head candidates).
    out = fine;
    box = zoom;
  }
  return out;
}

}  // namespace parallax::world
