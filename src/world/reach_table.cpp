// Reach tables from the dash model (rcssserver-facts.md 5.1, 5.2): acceleration
// effort_max * 100 * dash_power_rate * dir_rate, speed cap, decay, movement noise.
#include "world/reach_table.h"

#include <algorithm>
#include <cmath>

namespace parallax::world {

double dash_dir_rate(const rcss::ServerParams& sp, double rel_dir_deg) {
  const double a = std::fabs(geom::normalize_deg(rel_dir_deg));
  double r = a <= 90 ? sp.side_dash_rate + (1 - sp.side_dash_rate) * (1 - a / 90)
                     : sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1 - (a - 90) / 90);
  return std::clamp(r, 0.0, 1.0);
}

ReachTable::ReachTable(const rcss::ServerParams& sp, const rcss::PlayerType& type, int max_cycles) {
  max_cycles = std::max(1, max_cycles);
  rates_.side_dash_rate = sp.side_dash_rate;
  rates_.back_dash_rate = sp.back_dash_rate;
  accel_ = std::min(sp.player_accel_max, type.effort_max * sp.max_dash_power * type.dash_power_rate);
  const double decay = type.player_decay, vmax = type.player_speed_max;
  from_rest_.assign(max_cycles + 1, 0.0);
  accel_sum_.assign(max_cycles + 1, 0.0);
  noise_.assign(max_cycles + 1, 0.0);
  unknown_.assign(max_cycles + 1, 0.0);
  double v = 0, x = 0, gain = 0, gsum = 0;
  for (int k = 1; k <= max_cycles; ++k) {
    // Step-by-step from rest: accelerate, cap, move, decay.
    v = std::min(vmax, v + accel_);
    x += v;
    v *= decay;
    from_rest_[k] = x;
    // Linear part: an acceleration applied every cycle adds sum_{m=1..k} (1 - decay^m)/(1 - decay)
    // times itself to the position; the same gain carries the per-cycle noise.
    gain = gain * decay + 1.0;
    gsum += gain;
    accel_sum_[k] = gsum;
    noise_[k] = gsum * sp.player_rand * vmax;
    unknown_[k] = k * vmax * (1 + sp.player_rand);
  }
  dir_rate_.resize(kDirections);
  for (int i = 0; i < kDirections; ++i) dir_rate_[i] = dash_dir_rate(sp, 360.0 * i / kDirections);
}

int ReachTable::clamp_k(int k) const { return std::clamp(k, 0, max_cycles()); }

double ReachTable::from_rest(int k) const {
  if (from_rest_.empty() || k <= 0) return 0;
  if (k > max_cycles()) return from_rest_.back() + (k - max_cycles()) * from_rest_.back() / max_cycles();
  return from_rest_[k];
}

double ReachTable::dash_extra(int k, double rel_dir_deg) const {
  if (accel_sum_.empty() || k <= 0) return 0;
  return accel_ * dash_dir_rate(rates_, rel_dir_deg) * accel_sum_[clamp_k(k)];
}

double ReachTable::noise_extra(int k) const { return noise_.empty() || k <= 0 ? 0 : noise_[clamp_k(k)]; }

double ReachTable::unknown(int k) const {
  if (unknown_.empty() || k <= 0) return 0;
  return k > max_cycles() ? unknown_.back() * k / max_cycles() : unknown_[k];
}

geom::ConvexPolygon ReachTable::shape(int k) const {
  if (k <= 0 || accel_sum_.empty()) return geom::ConvexPolygon({geom::Vec2(0, 0)});
  return geom::ConvexPolygon::circle(geom::Vec2(0, 0), accel_ * accel_sum_[clamp_k(k)] + noise_extra(k),
                                     kDirections);
}

geom::ConvexPolygon ReachTable::shape_with_body(int k, double body_deg) const {
  if (k <= 0 || accel_sum_.empty()) return geom::ConvexPolygon({geom::Vec2(0, 0)});
  const double g = accel_ * accel_sum_[clamp_k(k)], n = noise_extra(k);
  // Radii per direction, pushed out by 1/cos(pi/n) so that the polygon contains the curve
  // between samples (the reach curve is smooth and its radius changes slowly).
  const double grow = 1.0 / std::cos(geom::kPi / kDirections);
  std::vector<geom::Vec2> pts;
  pts.reserve(kDirections);
  for (int i = 0; i < kDirections; ++i)
    pts.push_back(geom::polar((g * dir_rate_[i] + n) * grow * 1.02, body_deg + 360.0 * i / kDirections));
  return geom::ConvexPolygon::hull(std::move(pts));
}

}  // namespace parallax::world
