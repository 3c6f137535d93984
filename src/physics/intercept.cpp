// Interception; see intercept.h.
#include "physics/intercept.h"

#include <algorithm>

#include "physics/ball_model.h"

namespace parallax::physics {

std::vector<Vec2> ball_path(const ServerParams& sp, const BallState& ball, int n) {
  std::vector<Vec2> path;
  path.reserve(n + 1);
  BallState b = ball;
  path.push_back(b.pos);
  for (int k = 1; k <= n; ++k) {
    b = step_ball(sp, b);
    path.push_back(b.pos);
  }
  return path;
}

namespace {

// What a race needs before its first step: the control radius, the last cycle, and how far n
// full dashes straight ahead carry him from rest (his current velocity is in the drift term):
// nobody gets farther than that beyond his drift, which skips most n cheaply.
struct RaceSetup {
  double radius = 0.0;
  int last = 0;
  std::vector<double> from_rest;
};

RaceSetup race_setup(const ServerParams& sp, const PlayerType& type, const std::vector<Vec2>& path,
                     const InterceptOptions& opt, double reach) {
  RaceSetup r;
  r.radius = (reach > 0.0 ? reach : type.kickable_area(sp)) - opt.control_buffer;
  r.last = std::min<int>(opt.max_cycles, static_cast<int>(path.size()) - 1);
  r.from_rest.assign(std::max(r.last, 0) + 1, 0.0);
  const double a = std::min(sp.player_accel_max, opt.max_power * type.dash_power_rate * type.effort_max);
  double v = 0.0;
  for (int n = 1; n <= r.last; ++n) {
    v = std::min(type.player_speed_max, v + a);
    r.from_rest[n] = r.from_rest[n - 1] + v;
    v *= type.player_decay;
  }
  return r;
}

bool out_of_reach(const RaceSetup& r, const PlayerType& type, const PlayerState& s, const Vec2& target, int n) {
  return (drift_pos(type, s, n) - target).norm() - r.radius > r.from_rest[n] + 1e-6;
}

// The first cycle the cheap bound allows (0: within the radius now), -1 when none does.
int first_possible(const RaceSetup& r, const PlayerType& type, const PlayerState& s, const std::vector<Vec2>& path) {
  if (path.empty()) return -1;
  if ((path[0] - s.pos).norm() <= r.radius) return 0;
  for (int n = 1; n <= r.last; ++n)
    if (!out_of_reach(r, type, s, path[n], n)) return n;
  return -1;
}

}  // namespace

int intercept_lower_bound(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                          const std::vector<Vec2>& path, const InterceptOptions& opt, double reach) {
  return first_possible(race_setup(sp, type, path, opt, reach), type, s, path);
}

InterceptResult intercept(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                          const std::vector<Vec2>& path, const InterceptOptions& opt, double reach) {
  InterceptResult r;
  const RaceSetup rs = race_setup(sp, type, path, opt, reach);
  const double radius = rs.radius;
  ReachOptions ro;
  ro.tolerance = radius;
  ro.max_power = opt.max_power;
  const int start = first_possible(rs, type, s, path);
  if (start < 0) return r;
  if (start == 0) {
    r.cycles = 0;
    r.ball_pos = path[0];
    return r;
  }
  ReachPlan plan;
  plan.mode = ReachMode::kAuto;
  for (int n = start; n <= rs.last; ++n) {
    if (out_of_reach(rs, type, s, path[n], n)) continue;
    // One Markov policy (kAuto) for everyone: re-running it next cycle towards the same ball
    // position gives the same commands. The ball counts as reached at the first cycle the
    // player is within the radius of it, even before cycle n (he may cross its path early).
    PlayerState p = s;
    plan = ReachPlan{};
    for (int k = 1; k <= n; ++k) {
      const PlayerCommand c = reach_command(sp, type, p, path[n], ReachMode::kAuto, ro);
      if (k == 1) plan.first = c;
      if (c.action == BodyAction::kTurn) ++plan.turns;
      if (c.action == BodyAction::kDash) ++plan.dashes;
      p = step_player(sp, type, p, c);
      const double gap = (p.pos - path[k]).norm();
      if (gap > radius && out_of_reach(rs, type, p, path[n], n - k))
        break;  // path[n] is out of reach now: give up on this n
      if (gap <= radius) {
        r.cycles = k;
        r.turns = plan.turns;
        r.dashes = plan.dashes;
        r.mode = ReachMode::kAuto;
        r.ball_pos = path[k];
        r.first = plan.first;
        return r;
      }
    }
  }
  return r;
}

void InterceptTable::update(const ServerParams& sp, const BallState& ball,
                            const std::vector<InterceptPlayer>& players, const InterceptOptions& opt) {
  path_ = ball_path(sp, ball, opt.max_cycles);
  results_.assign(players.size(), InterceptResult{});
  fastest_teammate_ = fastest_opponent_ = self_ = -1;
  const PlayerType fallback = rcss::default_player_type(sp);
  // Opponents by their lower bound (then their order): once one has been raced, an opponent
  // whose bound is later, or as late and after him in the order (ties go to the first), cannot
  // be the fastest.
  std::vector<std::pair<int, std::size_t>> opponents;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const InterceptPlayer& p = players[i];
    if (p.self) self_ = static_cast<int>(i);
    if (opt.fastest_opponent_only && !p.teammate && !p.self) {
      const int lb = intercept_lower_bound(sp, p.type ? *p.type : fallback, p.state, path_, opt, p.reach);
      // No bound: no reach within max_cycles (cycles -1), exactly what his race would find.
      if (lb >= 0) opponents.emplace_back(lb, i);
      continue;
    }
    results_[i] = intercept(sp, p.type ? *p.type : fallback, p.state, path_, opt, p.reach);
    const int c = results_[i].cycles;
    if (c < 0) continue;
    int& best = p.teammate || p.self ? fastest_teammate_ : fastest_opponent_;
    if (best < 0 || c < results_[best].cycles) best = static_cast<int>(i);
  }
  std::sort(opponents.begin(), opponents.end());
  for (const auto& [lb, i] : opponents) {
    if (fastest_opponent_ >= 0) {
      const int best = results_[static_cast<std::size_t>(fastest_opponent_)].cycles;
      if (lb > best || (lb == best && static_cast<int>(i) > fastest_opponent_)) {
        results_[i].raced = false;
        continue;
      }
    }
    const InterceptPlayer& p = players[i];
    results_[i] = intercept(sp, p.type ? *p.type : fallback, p.state, path_, opt, p.reach);
    const int c = results_[i].cycles;
    if (c < 0) continue;
    if (fastest_opponent_ < 0 || c < results_[static_cast<std::size_t>(fastest_opponent_)].cycles ||
        (c == results_[static_cast<std::size_t>(fastest_opponent_)].cycles && static_cast<int>(i) < fastest_opponent_))
      fastest_opponent_ = static_cast<int>(i);
  }
}

int InterceptTable::teammate_cycles() const {
  return fastest_teammate_ < 0 ? -1 : results_[fastest_teammate_].cycles;
}
int InterceptTable::opponent_cycles() const {
  return fastest_opponent_ < 0 ? -1 : results_[fastest_opponent_].cycles;
}
int InterceptTable::self_cycles() const { return self_ < 0 ? -1 : results_[self_].cycles; }

const PlayerType& fastest_type(const ServerParams& sp, const std::vector<PlayerType>& types) {
  static const PlayerType fallback = rcss::default_player_type(ServerParams{});
  if (types.empty()) return fallback;
  const PlayerType* best = &types[0];
  for (const PlayerType& t : types)
    if (faster_type(sp, t, *best)) best = &t;
  return *best;
}

bool faster_type(const ServerParams& sp, const PlayerType& a, const PlayerType& b) {
  const double va = a.real_speed_max(sp), vb = b.real_speed_max(sp);
  return va > vb + 1e-9 ||
         (va > vb - 1e-9 && a.dash_power_rate * a.effort_max > b.dash_power_rate * b.effort_max);
}

}  // namespace parallax::physics
