// Mean and covariance of a 2-D Gaussian restricted to a convex polygon (or of the uniform
// distribution on it), optionally times a likelihood: the denoiser's "prediction inside the
// sighting region", and with gaussian_see the prediction weighted by the printed distances.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "geom/polygon.h"

namespace parallax::world {

struct Moments {
  bool ok = false;     // false when the polygon is empty or holds (almost) no prior mass
  geom::Vec2 mean{0, 0};
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  double log_mass = -1e300;  // log of the prior mass inside (up to a constant), for weighting
};

// log of a likelihood at a point (up to a constant), e.g. GaussianDistance::log_likelihood.
using LogLikelihood = std::function<double(const geom::Vec2&)>;

// Midpoint quadrature on a grid aligned with `axis_deg` (the sighting direction, so that the
// thin sector gets cells along its own axes). With `uniform` the Gaussian is ignored.
Moments truncated_moments(const geom::ConvexPolygon& region, const geom::Vec2& mu,
                          const Eigen::Matrix2d& cov, double axis_deg, bool uniform,
                          int n_along = 12, int n_across = 9);
// The same with the weights multiplied by exp(log_lik) (none when null or empty); log_mass is
// then the log of the mass of prior times likelihood. Up to three more passes zoom the grid onto
// +-5 sigma of the result while that is much smaller than the region, so that a likelihood
// narrower than the cells is still resolved.
Moments truncated_moments(const geom::ConvexPolygon& region, const geom::Vec2& mu,
                          const Eigen::Matrix2d& cov, double axis_deg, bool uniform,
                          const LogLikelihood* log_lik, int n_along = 12, int n_across = 9);

}  // namespace parallax::world
