// The server's distance quantisation (rcssserver-facts.md 4.2) run forwards and inverted: a
// printed distance becomes the exact band of true distances that print it.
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

}  // namespace parallax::world
