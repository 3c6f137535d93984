// How far a player of one type can get in k cycles, per direction: the worst-case growth of a
// player's region between sightings. Computed once per type from the player_type parameters.
#pragma once

#include <vector>

#include "geom/polygon.h"
#include "rcss/params.h"

namespace parallax::world {

class ReachTable {
 public:
  static constexpr int kDirections = 32;

  ReachTable() = default;
  ReachTable(const rcss::ServerParams& sp, const rcss::PlayerType& type, int max_cycles = 12);

  int max_cycles() const { return static_cast<int>(from_rest_.size()) - 1; }
  // Distance covered from rest in k cycles by full forward dashes (speed cap applied), no noise.
  double from_rest(int k) const;
  // Extra displacement in k cycles beyond the drift of the current velocity, dashing at full
  // power towards `rel_dir` degrees from the body (the v19 dash direction rates), no noise.
  double dash_extra(int k, double rel_dir_deg) const;
  // Largest displacement the server's movement noise can add in k cycles.
  double noise_extra(int k) const;
  // Upper bound on the displacement in k cycles with nothing known (any velocity, any body).
  double unknown(int k) const;

  // Reach shapes centred at the origin, circumscribing the reachable set:
  // body unknown (a circle), and body known (global body direction, dash rates per direction).
  geom::ConvexPolygon shape(int k) const;
  geom::ConvexPolygon shape_with_body(int k, double body_deg) const;

 private:
  int clamp_k(int k) const;
  std::vector<double> from_rest_, accel_sum_, noise_, unknown_;
  std::vector<double> dir_rate_;  // per direction relative to the body, kDirections entries
  double accel_ = 0;              // full-power acceleration
  rcss::ServerParams rates_;      // the dash direction rates
};

// Dash direction rate of the v19 model: 1 ahead, side_dash_rate at 90, back_dash_rate at 180.
double dash_dir_rate(const rcss::ServerParams& sp, double rel_dir_deg);

}  // namespace parallax::world
