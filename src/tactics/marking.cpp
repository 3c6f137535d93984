// Marking; see marking.h.
#include "tactics/marking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "tactics/goalie_geometry.h"

namespace parallax::tactics {

namespace {

const Vec2 kOurGoal(kGoalLineX, 0.0);
// The cost of a mark a marker may not take: above any stay cost, still finite for the solver.
constexpr double kNotHis = 1e6;

// Distance from `q` to the pass segment from `from` (length len, unit u) less what a player that
// far along the pass can cover sideways while the ball travels.
double lane_clearance(const Vec2& q, const Vec2& from, const Vec2& u, double len, double slope) {
  const Vec2 rel = q - from;
  const double along = std::clamp(rel.dot(u), 0.0, len);
  return (rel - u * along).norm() - slope * along;
}

double pass_term(const MarkOpponent& opp, const Vec2& ball, const std::vector<Vec2>& ours,
                 const MarkingOptions& opt) {
  const Vec2 d = opp.pos - ball;
  const double len = d.norm();
  if (len > opt.pass_range) return 0.0;
  if (len < 1e-6) return 1.0;
  const Vec2 u = d / len;
  double clear = opt.lane_full;
  for (const Vec2& q : ours) clear = std::min(clear, lane_clearance(q, ball, u, len, opt.lane_slope));
  return std::clamp(clear / opt.lane_full, 0.0, 1.0) * (1.0 - 0.5 * len / opt.pass_range);
}

// A strict weak order on opponents that does not depend on the list order: known numbers
// first, by number, then position, velocity, age, sigma.
bool canonical_less(const MarkOpponent& a, const MarkOpponent& b) {
  const auto key = [](const MarkOpponent& o) {
    return std::make_tuple(o.unum == 0, o.unum, o.pos.x(), o.pos.y(), o.vel.x(), o.vel.y(), o.age,
                           o.pos_sigma, o.goalie);
  };
  return key(a) < key(b);
}

bool canonical_less(const Marker& a, const Marker& b) {
  const auto key = [](const Marker& m) {
    return std::make_tuple(m.unum, m.pos.x(), m.pos.y(), m.home.x(), m.home.y());
  };
  return key(a) < key(b);
}

// Indices 0..n-1 sorted canonically by `items` (ties keep the given order: identical items).
template <class T>
std::vector<int> canonical_order(const std::vector<T>& items) {
  std::vector<int> idx(items.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    return canonical_less(items[static_cast<std::size_t>(a)], items[static_cast<std::size_t>(b)]);
  });
  return idx;
}

// The Hungarian algorithm with potentials for n <= m (rows <= columns), 1-based internally:
// for each row its column.
std::vector<int> hungarian_wide(const std::vector<std::vector<double>>& a, std::size_t n,
                                std::size_t m) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<std::size_t> p(m + 1, 0), way(m + 1, 0);  // p[j]: the row on column j (0: none)
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      if (j1 == 0) return std::vector<int>(n, -1);  // only with non-finite costs, excluded above
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_col(n, -1);
  for (std::size_t j = 1; j <= m; ++j)
    if (p[j] != 0) row_col[p[j] - 1] = static_cast<int>(j - 1);
  return row_col;
}

}  // namespace

double danger(const MarkOpponent& opp, const Vec2& ball, const std::vector<Vec2>& our_players,
              const MarkingOptions& opt) {
  const Vec2 from_goal = opp.pos - kOurGoal;
  const double goal_dist = from_goal.norm();
  const double g = std::clamp((opt.goal_far - goal_dist) / (opt.goal_far - opt.goal_near), 0.0, 1.0);
  const double angle = goal_dist < 1e-9 ? 0.0 : std::fabs(geom::dir_deg(from_goal));
  const double c = std::clamp(1.0 - angle / 90.0, 0.0, 1.0);
  double free = opt.free_full;
  for (const Vec2& q : our_players) free = std::min(free, geom::dist(q, opp.pos));
  const double f = std::clamp(free / opt.free_full, 0.0, 1.0);
  const double p = pass_term(opp, ball, our_players, opt);
  return g * (0.5 + 0.5 * c) * (0.55 + 0.2 * f + 0.25 * p);
}

Vec2 run_ahead(const MarkOpponent& opp, const MarkingOptions& opt) {
  const Vec2 step = opp.vel / opt.player_decay;  // his displacement a cycle while he keeps running
  const Vec2 to_goal = kOurGoal - opp.pos;
  const double n = to_goal.norm();
  if (n < 1e-6 || step.dot(to_goal) / n < opt.min_run_speed) return opp.pos;
  return clamp_to_pitch(opp.pos + step * opt.run_lead);
}

Vec2 mark_spot(const MarkOpponent& opp, const Vec2& ball, const MarkingOptions& opt) {
  const Vec2 at = run_ahead(opp, opt);  // a runner is marked where he is going
  const Vec2 to_goal = kOurGoal - at;
  const double goal_dist = to_goal.norm();
  const Vec2 to_ball = ball - at;
  const double ball_dist = to_ball.norm();
  const bool shooting = goal_dist < opt.shoot_dist;
  Vec2 spot = at;
  if (!shooting && ball_dist <= opt.lane_range && ball_dist > 1e-6) {
    spot = at + to_ball * (std::min(opt.lane_mark, 0.4 * ball_dist) / ball_dist);
  } else if (goal_dist > 1e-6) {
    const double k = std::clamp((goal_dist - 10.0) / 25.0, 0.0, 1.0);
    const double d = std::min(opt.near_mark + (opt.far_mark - opt.near_mark) * k, goal_dist);
    Vec2 dir = to_goal / goal_dist;
    if (shooting && ball_dist <= opt.pass_range && ball_dist > 1e-6) {
      const Vec2 lean = dir + (to_ball / ball_dist) * opt.ball_lean;
      // Ball straight behind him: the lean nearly cancels the goal side; stay goal-side then.
      if (lean.norm() > 0.5) dir = lean.normalized();
    }
    spot = at + dir * d;
  }
  return keep_out_of_goal_area(clamp_to_pitch(spot), at);
}

std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size();
  if (n == 0) return {};
  const std::size_t m = cost[0].size();
  for (const auto& row : cost)
    if (row.size() != m) return std::vector<int>(n, -1);
  if (m == 0) return std::vector<int>(n, -1);
  // Non-finite entries become a prohibitive finite cost, and such pairs are reported as -1.
  double big = 1.0;
  for (const auto& row : cost)
    for (double c : row)
      if (std::isfinite(c)) big = std::max(big, std::fabs(c));
  big *= 4.0 * static_cast<double>(std::max(n, m)) + 4.0;
  const bool wide = n <= m;
  const std::size_t r = wide ? n : m, c = wide ? m : n;
  std::vector<std::vector<double>> a(r, std::vector<double>(c));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      const double v = std::isfinite(cost[i][j]) ? cost[i][j] : big;
      (wide ? a[i][j] : a[j][i]) = v;
    }
  const std::vector<int> rc = hungarian_wide(a, r, c);
  std::vector<int> out(n, -1);
  for (std::size_t k = 0; k < r; ++k) {
    if (rc[k] < 0) continue;
    const std::size_t i = wide ? k : static_cast<std::size_t>(rc[k]);
    const std::size_t j = wide ? static_cast<std::size_t>(rc[k]) : k;
    if (std::isfinite(cost[i][j])) out[i] = static_cast<int>(j);
  }
  return out;
}

std::vector<Assignment> assign_marks(const std::vector<Marker>& markers,
                                     const std::vector<MarkOpponent>& opponents, const Vec2& ball,
                                     int holder, const std::vector<Vec2>& others,
                                     const MarkingOptions& opt, const std::vector<Assignment>& previous) {
  if (markers.empty()) return {};
  // The threats, canonically ordered, then by danger (stable: ties stay canonical).
  struct Threat {
    int index;
    double danger;
    Vec2 spot;
  };
  std::vector<Threat> threats;
  for (int i : canonical_order(opponents)) {
    const MarkOpponent& o = opponents[static_cast<std::size_t>(i)];
    if (i == holder || o.goalie || o.age > opt.max_age || o.pos.x() > opt.max_x) continue;
    const double d = danger(o, ball, others, opt);
    if (d < opt.min_danger) continue;
    threats.push_back({i, d, Vec2::Zero()});
  }
  std::stable_sort(threats.begin(), threats.end(),
                   [](const Threat& a, const Threat& b) { return a.danger > b.danger; });
  if (threats.size() > markers.size()) threats.resize(markers.size());
  for (Threat& t : threats) t.spot = mark_spot(opponents[static_cast<std::size_t>(t.index)], ball, opt);

  // Rows: markers in canonical order; columns: the threats, then one "stay in zone" per marker.
  const std::vector<int> rows = canonical_order(markers);
  const std::size_t nt = threats.size();
  std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(nt + rows.size(), opt.stay_cost));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Marker& m = markers[static_cast<std::size_t>(rows[r])];
    for (std::size_t t = 0; t < nt; ++t) {
      if (m.keep_side != 0 && threats[t].spot.y() * m.keep_side < -opt.keep_side_slack) {
        cost[r][t] = kNotHis;  // the other side of our goal: he stays rather than go there
        continue;
      }
      cost[r][t] = geom::dist(m.pos, threats[t].spot) +
                   opt.home_weight * geom::dist(m.home, threats[t].spot) -
                   opt.danger_bonus * threats[t].danger;
      const int opp_unum = opponents[static_cast<std::size_t>(threats[t].index)].unum;
      for (const Assignment& a : previous)
        if (opp_unum > 0 && a.marker_unum == m.unum && a.opponent_unum == opp_unum) cost[r][t] -= opt.keep_bonus;
    }
  }
  const std::vector<int> col = min_cost_assignment(cost);
  std::vector<Assignment> out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (col[r] < 0 || static_cast<std::size_t>(col[r]) >= nt || cost[r][static_cast<std::size_t>(col[r])] >= kNotHis)
      continue;
    const Threat& t = threats[static_cast<std::size_t>(col[r])];
    const Marker& m = markers[static_cast<std::size_t>(rows[r])];
    out.push_back({m.unum, rows[r], t.index, opponents[static_cast<std::size_t>(t.index)].unum,
                   t.spot, t.danger});
  }
  return out;  // rows are in canonical marker order: by number
}

}  // namespace parallax::tactics
