// The server's distance quantisation (rcssserver-facts.md 4.2) run forwards and inverted: a
// printed distance becomes the exact band of true distances that print it. With v19's
// (gaussian_see) a printed distance is a noisy sample instead: its band is a confidence band and
// its likelihood is what the filters weight by.
#pragma once

#include <optional>

#include "geom/vec2.h"

namespace parallax::world {

struct Band {
  double lo = 0, hi = 0;
  double mid() const { return 0.5 * (lo + hi); }
  double width() const { return hi - lo; }
  bool contains(double d, double tol = 1e-9) const { return d >= lo - tol && d <= hi + tol; }
};

// rint(v / q) * q, the server's Quantize().
double quantize(double v, double q);
// exp(rint(ln(x + EPS) / q) * q): the log quantisation.
double log_quantize(double x, double q);
// What the server prints for true distance d and focus distance fd (fd = d when the focus point
// is the observer itself) with log step q (0.1 ball and players, 0.01 flags and goals).
double printed_distance(double d, double fd, double q);

// Every true distance that prints `printed` when the focus point is the observer (fd = d).
// Exact up to the measure-zero rounding ties.
Band invert_distance(double printed, double q);

// The same with a focus point away from the observer. `focus` is the focus point relative to
// the observer and `dir` the direction of the sighting (same frame, degrees); `dir_halfwidth`
// the angular half width of the direction band. A superset of the true band: the focus term's
// sawtooth is bounded by its worst case, which is tight when the object is near the focus.
Band invert_distance_focus(double printed, double q, const geom::Vec2& focus, double dir_deg,
                           double dir_halfwidth_deg = 0.5);

// dist_chg/dir_chg -> the observed object's velocity relative to the observer, in the sight
// frame (x along the line of sight, y towards positive direction), with 1-sigma errors.
struct RelVelocity {
  geom::Vec2 v{0, 0};
  double sigma_along = 0, sigma_across = 0;
};
RelVelocity relative_velocity(double printed_dist, double dist_chg, double dir_chg);

// ---------------------------------------------------------------------------- gaussian_see
// The v19 `(gaussian_see)` model (rcssserver visualsenderplayer.cpp,
// GaussianObservation::calcDistImpl): printed = max(0, N(d, sigma)) with
// sigma = d * rate + fd * focus_rate, printed unrounded (the stream's 6 significant digits).
// d is the true distance, fd the object's distance from the observer's focus point. The rates
// are the observer's own player type's (HeteroPlayer::distNoiseRate() and friends, which
// setDefaultGaussianObservationParams copies from the server_param values for every type):
// dist_noise_rate / focus_dist_noise_rate for ball and players (calcDist), land_dist_noise_rate /
// land_focus_dist_noise_rate for flags and goals (calcDistLandmark). Lines keep the quantisation.
struct GaussianDistance {
  double printed = 0;
  double rate = 0, focus_rate = 0;
  // The focus point relative to the observer, in the frame of the positions handed to
  // log_likelihood (0, 0 when it is the observer himself: then fd = d).
  geom::Vec2 focus{0, 0};
  // Added in quadrature to the server's sigma: what the observer's own position error adds.
  double extra_sigma = 0;

  double sigma(double d, double fd) const { return d * rate + fd * focus_rate; }
  // The server's sigma for the object at `rel` (object minus observer).
  double sigma_at(const geom::Vec2& rel) const { return sigma(rel.norm(), (rel - focus).norm()); }
  // log p(printed | object at rel), up to a constant that does not depend on rel: the normal
  // density, or the clipped mass P(N <= 0) when 0 was printed.
  double log_likelihood(const geom::Vec2& rel) const;
};

// How many sigmas a gaussian band spans on each side. Inside the band the denoiser weights by
// log_likelihood, so the band is not the estimate: it is the support, and a gate that cuts the
// prediction's tail when the motion model missed something (an unseen kick). Measured on
// match-01 redrawn with this model (6 observers, on 31db89b; docs/world_model.md): players do not
// care (3-sigma 0.353 m, 2 to 4 sigma within 3 mm); the ball goes 0.635 (4) 0.620 (3) 0.610 (2.5)
// 0.603 (2). 2.5 takes most of that while still holding the truth in 98.8 % of sightings (2
// sigma: 95.4 %, fitting the ball's motion model's flaw into the measurement).
inline constexpr double kGaussianBandK = 2.5;
// Flags: a see's bands are intersected, 10 to 25 of them, and a band that misses the truth makes
// the region miss it. At 4 sigma each misses 6.3e-5, so all of 20 hold the truth in 99.9 % of
// sees (3 sigma: 94.7 %). Measured self error: 0.050 (2.5) 0.041 (3) 0.040 (4) 0.041 (5).
inline constexpr double kGaussianFlagBandK = 4.0;

// Every true distance d along the sighting direction `dir_deg` (+- `dir_halfwidth_deg`, same frame
// as g.focus) with |printed - d| <= k * sigma(d, fd(d)), clipped at 0. Without a focus point
// (g.focus = 0) this is exactly [printed / (1 + k c), printed / (1 - k c)], c = rate + focus_rate;
// with one, fd is bounded by its largest value over the direction band (a superset).
Band gaussian_band(const GaussianDistance& g, double dir_deg, double dir_halfwidth_deg, double k);

// dist_chg/dir_chg of gaussian_see (GaussianObservation::calcVel): dir_chg as in the quantised
// model, dist_chg = Quantize(raw * printed / d, 0.01). `rel_sigma` is the distance's relative
// 1-sigma error (sigma / d), which now scales both components.
RelVelocity relative_velocity_gaussian(double printed_dist, double dist_chg, double dir_chg,
                                       double rel_sigma);

}  // namespace parallax::world
