// Band inversion of the log quantisation. The no-focus case enumerates the few quantisation
// indices k whose value exp(k q) prints the seen distance; the focus case bisects monotone bounds.
#include "world/vision_band.h"

#include <algorithm>
#include <cmath>

namespace parallax::world {

namespace {
constexpr double kEps = 1e-10;  // the server's EPS inside ln(x + EPS)
}

double quantize(double v, double q) { return std::rint(v / q) * q; }

double log_quantize(double x, double q) { return std::exp(quantize(std::log(x + kEps), q)); }

double printed_distance(double d, double fd, double q) {
  const double obs = std::max(0.0, d - ((fd - log_quantize(fd, q)) + (d - log_quantize(d, q))) / 2.0);
  return quantize(obs, 0.1);
}

Band invert_distance(double printed, double q) {
  if (!std::isfinite(printed) || !(q > 0)) return Band{0, 0};
  printed = std::max(0.0, printed);
  // Q(d) must land in [printed - 0.05, printed + 0.05]; k ranges over the indices whose
  // value exp(k q) does. Check candidates with the forward rounding to be exact.
  const double lo_v = std::max(printed - 0.05, 1e-300), hi_v = printed + 0.05;
  const long k_lo = static_cast<long>(std::floor(std::log(lo_v) / q)) - 1;
  const long k_hi = static_cast<long>(std::ceil(std::log(hi_v) / q)) + 1;
  long first = 0, last = -1;
  bool any = false;
  for (long k = k_lo; k <= k_hi; ++k) {
    if (std::fabs(quantize(std::exp(k * q), 0.1) - printed) > 1e-6) continue;
    if (!any) first = k;
    last = k;
    any = true;
  }
  if (printed < 0.05) {
    // Everything small enough prints 0 (or a tiny value): the band starts at 0.
    return Band{0, any ? std::exp((last + 0.5) * q) : 0.05 * std::exp(q / 2)};
  }
  if (!any) {
    // Not a printable value (e.g. gaussian_see): the widest band around it.
    return Band{std::max(0.0, (printed - 0.05) * std::exp(-q / 2)), (printed + 0.05) * std::exp(q / 2)};
  }
  // Q(d) = exp(k q) exactly when ln(d + EPS)/q rounds to k.
  return Band{std::max(0.0, std::exp((first - 0.5) * q) - kEps), std::exp((last + 0.5) * q) - kEps};
}

Band invert_distance_focus(double printed, double q, const geom::Vec2& focus, double dir_deg,
                           double dir_halfwidth_deg) {
  if (!std::isfinite(printed) || !(q > 0)) return Band{0, 0};
  printed = std::max(0.0, printed);
  const geom::Vec2 u = geom::polar(1.0, dir_deg);
  const double spread = std::sin(std::fabs(dir_halfwidth_deg) * geom::kDeg2Rad) + 1e-9;
  const double up = std::exp(q / 2) - 1, down = 1 - std::exp(-q / 2);
  // Bounds of the observed value for a true distance d: the own term (d + Q(d))/2 is exact, the
  // focus term -(fd - Q(fd))/2 is bounded by the sawtooth's extremes at the largest fd.
  auto fd_max = [&](double d) { return (u * d - focus).norm() + d * spread; };
  auto obs_hi = [&](double d) { return 0.5 * (d + log_quantize(d, q)) + 0.5 * up * fd_max(d) + 1e-9; };
  auto obs_lo = [&](double d) { return 0.5 * (d + log_quantize(d, q)) - 0.5 * down * fd_max(d) - 1e-9; };
  // Both bounds increase with d (slope at least 1/2 - q/4), so bisection finds the ends.
  auto first_at_least = [&](auto f, double target) {
    double a = 0, b = 2 * printed + 10;
    if (f(a) >= target) return a;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) >= target ? b : a) = m;
    }
    return b;
  };
  const double lo = printed < 0.05 ? 0.0 : first_at_least(obs_hi, printed - 0.05);
  const double hi = first_at_least(obs_lo, printed + 0.05);
  return Band{lo, std::max(lo, hi)};
}

RelVelocity relative_velocity(double printed_dist, double dist_chg, double dir_chg) {
  RelVelocity r;
  const double d = std::max(printed_dist, 0.1);
  r.v = geom::Vec2(dist_chg, dir_chg * geom::kDeg2Rad * d);
  // dist_chg = dist * Quantize(raw / d, 0.02): +-0.01 d of rounding, plus the +-5 % of dist/d.
  // dir_chg is rounded to 0.1 degree. Uniform errors: sigma = half width / sqrt(3).
  r.sigma_along = (0.01 * d + 0.05 * std::fabs(dist_chg)) / std::sqrt(3.0) + 0.003;
  r.sigma_across = (0.05 * geom::kDeg2Rad * d + 0.05 * std::fabs(r.v.y())) / std::sqrt(3.0) + 0.003;
  return r;
}

}  // namespace parallax::world
