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
  // Both bounds increase with d (slope at least 1/2 - q/4), so bisection finds the ends. 26
  // halvings of the bracket leave it under 2e-6 m at 50 m (each costs a log and an exp; this
  // was a sixth of a player's CPU with 60); the ends are widened by the last bracket so the band
  // stays a superset.
  constexpr int kHalvings = 26;
  auto first_at_least = [&](auto f, double target, double* width) {
    double a = 0, b = 2 * printed + 10;
    *width = 0.0;
    if (f(a) >= target) return a;
    for (int i = 0; i < kHalvings; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) >= target ? b : a) = m;
    }
    *width = b - a;
    return b;
  };
  double w_lo = 0.0, w_hi = 0.0;
  const double lo = printed < 0.05 ? 0.0 : std::max(0.0, first_at_least(obs_hi, printed - 0.05, &w_lo) - w_lo);
  const double hi = first_at_least(obs_lo, printed + 0.05, &w_hi);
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

double GaussianDistance::log_likelihood(const geom::Vec2& rel) const {
  const double d = rel.norm();
  const double s0 = sigma(d, (rel - focus).norm());
  const double s = std::max(1e-4, std::sqrt(s0 * s0 + extra_sigma * extra_sigma));
  if (printed <= 0) {
    // The server printed max(0, N(d, s)): 0 has the mass P(N(d, s) <= 0) = erfc(x) / 2.
    const double x = d / (s * std::sqrt(2.0));
    if (x < 5) return std::log(0.5 * std::erfc(x));
    return -x * x - std::log(2.0 * x * std::sqrt(geom::kPi));  // erfc's asymptote: no log(0)
  }
  const double z = (printed - d) / s;
  return -std::log(s) - 0.5 * z * z;
}

Band gaussian_band(const GaussianDistance& g, double dir_deg, double dir_halfwidth_deg, double k) {
  if (!std::isfinite(g.printed) || !(k > 0) || !(g.rate >= 0) || !(g.focus_rate >= 0)) return Band{0, 0};
  const double p = std::max(0.0, g.printed);
  const double c = g.rate + g.focus_rate;
  const double F = g.focus.norm();
  if (!(F > 1e-9)) {
    // fd = d: |p - d| <= k c d.
    return Band{p / (1 + k * c), k * c < 1 ? p / (1 - k * c) : std::max(250.0, 10 * p)};
  }
  // fd is largest where the direction is furthest from the focus point's direction.
  const double delta = std::min(180.0, std::fabs(geom::angle_diff_deg(dir_deg, geom::dir_deg(g.focus))) +
                                           std::fabs(dir_halfwidth_deg));
  const double cos_delta = std::cos(delta * geom::kDeg2Rad);
  auto s_max = [&](double d) {
    return g.sigma(d, std::sqrt(std::max(0.0, d * d + F * F - 2 * d * F * cos_delta)));
  };
  // Both d + k s(d) and d - k s(d) increase with d while k c < 1 (|d fd / d d| <= 1).
  auto bisect = [](auto f, double target, double a, double b) {
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) >= target ? b : a) = m;
    }
    return 0.5 * (a + b);
  };
  auto upper = [&](double d) { return d + k * s_max(d); };
  auto lower = [&](double d) { return d - k * s_max(d); };
  const double lo = upper(0) >= p ? 0.0 : bisect(upper, p, 0.0, p);
  if (!(k * c < 1)) return Band{lo, std::max(250.0, 10 * p + k * g.focus_rate * F)};
  double b = std::max(2 * p, 1.0);
  while (lower(b) <= p && b < 1e6) b *= 2;
  const double hi = bisect(lower, p + 1e-12, p, b);
  return Band{lo, std::max(lo, hi)};
}

RelVelocity relative_velocity_gaussian(double printed_dist, double dist_chg, double dir_chg,
                                       double rel_sigma) {
  RelVelocity r;
  const double d = std::max(printed_dist, 0.1);
  r.v = geom::Vec2(dist_chg, dir_chg * geom::kDeg2Rad * d);
  // dist_chg = Quantize(raw * printed / d, 0.01): +-0.005 of rounding (uniform), and the factor
  // printed / d = 1 + N(0, rel_sigma). dir_chg is rounded to 0.1 degree, and turned into a speed
  // with the printed distance, so the same factor scales it.
  const double rel = std::max(0.0, rel_sigma);
  r.sigma_along = std::hypot(0.005 / std::sqrt(3.0), rel * std::fabs(dist_chg)) + 0.003;
  r.sigma_across = std::hypot(0.05 * geom::kDeg2Rad * d / std::sqrt(3.0), rel * std::fabs(r.v.y())) + 0.003;
  return r;
}

}  // namespace parallax::world
