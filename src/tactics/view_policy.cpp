// The view policy; see view_policy.h.
#include "tactics/view_policy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "geom/angle.h"

namespace parallax::tactics {

namespace {

constexpr double kNeckStep = 5.0;       // degrees between candidate necks
constexpr double kKeepWidth = 0.97;     // another width must cost 3 % less to replace the current one
constexpr double kFocusGain = 0.95;     // a focus point must cut the cost by 5 % to be used
constexpr double kNearBallFocusDist = 5.0;    // a ball this near ...
constexpr double kNearBallFocusWeight = 10.0;  // ... weighs this many times more for the focus
constexpr double kNearBallFocusFar = 15.0;     // falling to its plain weight here
constexpr double kDirSigmaPerM = 0.5 * geom::kDeg2Rad / 1.7320508;  // rounding to 1 degree, uniform
constexpr double kFusion = 0.7;  // a sighting fused with the prediction: the filter's error after a see

// The error an object has right after a see, at distance d.
double after_see_sigma(double d) {
  const double s = sighting_sigma(d, d), a = d * kDirSigmaPerM;
  return kFusion * std::sqrt(s * s + a * a);
}

// Where each target is at each cycle of the horizon, as seen from where we will be: direction,
// distance, and the margin inside the cone edge it needs (its error seen at that distance).
struct Sample {
  double dir = 0, dist = 0, margin = 0, seen_sigma = 0;
  bool near = false;  // within visible_distance: sensed whatever the head does
};

struct Horizon {
  int steps = 0;
  std::size_t n = 0;
  std::vector<Sample> s;  // [t * n + i], t = 1..steps at (t - 1)
  const Sample& at(int t, std::size_t i) const { return s[static_cast<std::size_t>(t - 1) * n + i]; }
};

Horizon sample(const ViewSetup& setup, const std::vector<ViewTarget>& targets) {
  Horizon h;
  h.steps = std::max(1, setup.horizon);
  h.n = targets.size();
  h.s.resize(static_cast<std::size_t>(h.steps) * h.n);
  for (int t = 1; t <= h.steps; ++t) {
    const Vec2 me = setup.self + setup.self_vel * std::min(t, 2);
    for (std::size_t i = 0; i < h.n; ++i) {
      const ViewTarget& g = targets[i];
      const double travel = g.ball ? (1.0 - std::pow(setup.ball_decay, t)) / (1.0 - setup.ball_decay) : std::min(t, 3);
      const Vec2 rel = g.pos + g.vel * travel - me;
      Sample& x = h.s[static_cast<std::size_t>(t - 1) * h.n + i];
      x.dist = rel.norm();
      x.dir = geom::dir_deg(rel);
      x.near = x.dist < setup.visible_distance - 0.2 && !g.contested;
      const double u = std::min(setup.max_sigma, g.sigma + g.growth * t);
      x.margin = 1.0 + std::atan2(u, std::max(x.dist, 0.5)) * geom::kRad2Deg;
      x.seen_sigma = after_see_sigma(x.dist);
    }
  }
  return h;
}

struct Track {
  double base = 0;
  int ref = 0;
};

double sigma_at(const ViewSetup& setup, const ViewTarget& g, const Track& k, int t) {
  return std::min(setup.max_sigma, k.base + g.growth * (t - k.ref));
}

bool visible(const Sample& x, double head, double half) {
  if (x.near) return true;
  const double m = std::min(x.margin, 0.5 * half);
  return std::fabs(geom::angle_diff_deg(x.dir, head)) <= half - m;
}

// The neck (relative to body_next) whose see at cycle t removes the most weighted squared error,
// among those that keep every required target in the cone when any does. Each target adds its
// gain to the necks whose cone holds it, an interval of the neck grid (a difference array, so a
// see costs targets + necks, not their product). Ties: the middle of the widest run of equally
// good necks, which centres the cone on what it sees.
double greedy_neck(const ViewSetup& setup, const std::vector<ViewTarget>& targets, const Horizon& h,
                   const std::vector<Track>& tracks, int t, double half) {
  const int k = static_cast<int>(std::floor((setup.neck_max - setup.neck_min) / kNeckStep + 1e-9)) + 1;
  std::vector<double> gain(static_cast<std::size_t>(k) + 1, 0.0);
  std::vector<int> required(static_cast<std::size_t>(k) + 1, 0);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Sample& x = h.at(t, i);
    if (x.near) continue;  // seen by every neck
    const double u = sigma_at(setup, targets[i], tracks[i], t);
    const double g = targets[i].weight * std::max(0.0, u * u - x.seen_sigma * x.seen_sigma) + 1e-6 * targets[i].weight;
    const double reach = half - std::min(x.margin, 0.5 * half);
    const double a = geom::angle_diff_deg(x.dir, setup.body_next);
    for (const double c : {a - 360.0, a, a + 360.0}) {
      const int lo = std::max(0, static_cast<int>(std::ceil((c - reach - setup.neck_min) / kNeckStep - 1e-9)));
      const int hi = std::min(k - 1, static_cast<int>(std::floor((c + reach - setup.neck_min) / kNeckStep + 1e-9)));
      if (lo > hi) continue;
      gain[static_cast<std::size_t>(lo)] += g;
      gain[static_cast<std::size_t>(hi) + 1] -= g;
      if (targets[i].required) {
        ++required[static_cast<std::size_t>(lo)];
        --required[static_cast<std::size_t>(hi) + 1];
      }
    }
  }
  // Prefix sums: the gain and the required count of each neck.
  double run_gain = 0.0;
  int run_req = 0;
  int most_req = 0;
  std::vector<double> g(static_cast<std::size_t>(k));
  std::vector<int> r(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j) {
    run_gain += gain[static_cast<std::size_t>(j)];
    run_req += required[static_cast<std::size_t>(j)];
    g[static_cast<std::size_t>(j)] = run_gain;
    r[static_cast<std::size_t>(j)] = run_req;
    most_req = std::max(most_req, run_req);
  }
  double best = -1.0;
  for (int j = 0; j < k; ++j)
    if (r[static_cast<std::size_t>(j)] == most_req) best = std::max(best, g[static_cast<std::size_t>(j)]);
  const double tol = 1e-3 * std::max(best, 1e-9);
  int run_start = -1, best_start = 0, best_len = 0;
  for (int j = 0; j <= k; ++j) {
    const bool top = j < k && r[static_cast<std::size_t>(j)] == most_req && g[static_cast<std::size_t>(j)] >= best - tol;
    if (top && run_start < 0) run_start = j;
    if (!top && run_start >= 0) {
      const int len = j - run_start;
      if (len > best_len) best_len = len, best_start = run_start;
      run_start = -1;
    }
  }
  return setup.neck_min + kNeckStep * (best_start + 0.5 * (best_len - 1));
}

// The horizon's cost; `first_neck` fixes the first see's neck, or NaN to choose it greedily.
double run_plan(const ViewSetup& setup, const std::vector<ViewTarget>& targets, const Horizon& h,
                rcss::ViewWidth width, double first_neck, double* chosen_first) {
  const double half = view_half_angle(width, setup.visible_angle);
  const int first = cycles_to_next_see(width, setup.cycles_since_see);
  const int every = see_interval(width);
  std::vector<Track> tracks(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) tracks[i].base = targets[i].sigma;
  double cost = 0.0;
  for (int t = 1; t <= h.steps; ++t) {
    if (t >= first && (t - first) % every == 0) {
      double neck = first_neck;
      if (t != first || std::isnan(neck)) neck = greedy_neck(setup, targets, h, tracks, t, half);
      if (t == first && chosen_first) *chosen_first = neck;
      const double head = setup.body_next + neck;
      for (std::size_t i = 0; i < targets.size(); ++i) {
        const Sample& x = h.at(t, i);
        if (!visible(x, head, half)) continue;
        const double u = sigma_at(setup, targets[i], tracks[i], t);
        if (u > x.seen_sigma) tracks[i] = Track{x.seen_sigma, t};
      }
    }
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double u = sigma_at(setup, targets[i], tracks[i], t);
      cost += targets[i].weight * u * u;
    }
  }
  return cost;
}

}  // namespace

double view_half_angle(rcss::ViewWidth w, double visible_angle) {
  switch (w) {
    case rcss::ViewWidth::kNarrow: return visible_angle / 3.0;
    case rcss::ViewWidth::kNormal: return visible_angle * 2.0 / 3.0;
    case rcss::ViewWidth::kWide: return visible_angle;
  }
  return visible_angle * 2.0 / 3.0;
}

bool neck_can_hold(double dir, double body, rcss::ViewWidth w, double visible_angle, double neck_min,
                   double neck_max, double margin) {
  const double rel = geom::angle_diff_deg(dir, body);
  const double half = view_half_angle(w, visible_angle) - margin;
  return rel <= neck_max + half && rel >= neck_min - half;
}

int see_interval(rcss::ViewWidth w) {
  switch (w) {
    case rcss::ViewWidth::kNarrow: return 1;
    case rcss::ViewWidth::kNormal: return 2;
    case rcss::ViewWidth::kWide: return 3;
  }
  return 2;
}

int cycles_to_next_see(rcss::ViewWidth w, int since) { return std::max(1, see_interval(w) - std::max(0, since)); }

double sighting_sigma(double d, double fd) {
  // Each log-quantisation error is about uniform within +-(e^0.05 - 1) of its distance; the two
  // are the same error when fd = d and grow independent as ln(fd/d) moves a step (0.1) away.
  constexpr double kHalfBand = 0.05127;  // e^0.05 - 1
  d = std::max(d, 0.0);
  fd = std::max(fd, 0.0);
  const double a = kHalfBand * d, b = kHalfBand * fd;
  const double rho = (d > 1e-6 && fd > 1e-6) ? std::max(0.0, 1.0 - std::fabs(std::log(fd / d)) / 0.1) : 0.0;
  const double var = (a * a + b * b + 2.0 * rho * a * b) / 12.0 + 0.01 / 12.0;
  return std::sqrt(var);
}

double plan_cost(const ViewSetup& setup, const std::vector<ViewTarget>& targets, rcss::ViewWidth width,
                 double first_neck) {
  const Horizon h = sample(setup, targets);
  return run_plan(setup, targets, h, width, first_neck, nullptr);
}

ViewPlan plan_view(const ViewSetup& setup, const std::vector<ViewTarget>& targets) {
  const Horizon h = sample(setup, targets);
  const std::array<std::pair<rcss::ViewWidth, bool>, 3> widths = {
      {{rcss::ViewWidth::kNarrow, setup.narrow_ok}, {rcss::ViewWidth::kNormal, setup.normal_ok}, {rcss::ViewWidth::kWide, setup.wide_ok}}};
  ViewPlan best;
  bool any = false;
  std::optional<ViewPlan> current;
  for (const auto& [w, ok] : widths) {
    if (!ok) continue;
    ViewPlan p;
    p.width = w;
    p.next_see_in = cycles_to_next_see(w, setup.cycles_since_see);
    p.cost = run_plan(setup, targets, h, w, std::nan(""), &p.neck);
    if (w == setup.current) current = p;
    if (!any || p.cost < best.cost) best = p;
    any = true;
  }
  if (!any) {
    best.width = setup.current;
    best.next_see_in = cycles_to_next_see(setup.current, setup.cycles_since_see);
    return best;
  }
  // Keep the current width unless another is clearly better: flapping costs see timing.
  if (current && best.width != current->width && best.cost > kKeepWidth * current->cost) return *current;
  return best;
}

FocusChoice choose_focus(const Vec2& self, double head, double half, const std::vector<ViewTarget>& targets,
                         double visible_distance, double max_focus_dist) {
  struct InView {
    Vec2 rel;
    double dist, weight;
    bool in_cone;  // a focus candidate (the server clamps the focus to the cone)
  };
  // Every object the see reports: those in the cone and those within visible_distance in any
  // direction. The server quantises both against the focus point (rcssserver
  // VisualSenderPlayerV1::sendHighBall, calcNoisyDist): leaving the near ones out, the focus went
  // 15-20 m away while the ball lay 1-3 m from the player, and his estimate of it was 0.3 m off
  // along the line of sight one cycle in ten (p90 of the radial error, 2 matches, dbg2).
  std::vector<InView> in_view;
  std::vector<int> index;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Vec2 rel = targets[i].pos - self;
    const double d = rel.norm();
    if (targets[i].weight <= 0 || d < 1e-6) continue;
    const bool in_cone = std::fabs(geom::angle_diff_deg(geom::dir_deg(rel), head)) <= half;
    if (!in_cone && d >= visible_distance) continue;
    // The ball within a few metres is kicked, tackled or taken within a cycle or two: its
    // distance error goes straight into the kick's power (the kickable-margin term of kick_power)
    // and the tackle's chance, far beyond what its weight in the view plan says.
    const double near = std::clamp((kNearBallFocusFar - d) / (kNearBallFocusFar - kNearBallFocusDist), 0.0, 1.0);
    const double w = targets[i].weight * (targets[i].ball ? 1.0 + (kNearBallFocusWeight - 1.0) * near : 1.0);
    in_view.push_back({rel, d, w, in_cone});
    index.push_back(static_cast<int>(i));
  }
  auto cost = [&](const Vec2& focus, bool observer) {
    double c = 0.0;
    for (const auto& v : in_view) {
      const double s = sighting_sigma(v.dist, observer ? v.dist : (v.rel - focus).norm());
      c += v.weight * s * s;
    }
    return c;
  };
  FocusChoice best;
  const double base = cost(Vec2::Zero(), true);
  double best_cost = base * kFocusGain;
  for (std::size_t k = 0; k < in_view.size(); ++k) {
    if (!in_view[k].in_cone) continue;
    const double dist = std::min(in_view[k].dist, max_focus_dist);
    const double dir = geom::angle_diff_deg(geom::dir_deg(in_view[k].rel), head);
    const Vec2 focus = geom::polar(dist, head + dir);
    const double c = cost(focus, false);
    if (c < best_cost) {
      best_cost = c;
      best = FocusChoice{dist, dir, index[k]};
    }
  }
  return best;
}

}  // namespace parallax::tactics
