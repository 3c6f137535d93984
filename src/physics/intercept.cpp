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

InterceptResult intercept(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                          const std::vector<Vec2>& path, const InterceptOptions& opt, double reach) {
  InterceptResult r;
  const double radius = (reach > 0.0 ? reach : type.kickable_area(sp)) - opt.control_buffer;
  ReachOptions ro;
  ro.tolerance = radius;
  ro.max_power = opt.max_power;
  if ((path[0] - s.pos).norm() <= radius) {
    r.cycles = 0;
    r.ball_pos = path[0];
    return r;
  }
  // Nobody covers more than the type's top speed per cycle beyond his drift: skips most n cheaply.
  const double vmax = type.player_speed_max;
  const int last = std::min<int>(opt.max_cycles, static_cast<int>(path.size()) - 1);
  for (int n = 1; n <= last; ++n) {
    const Vec2& b = path[n];
    if ((drift_pos(type, s, n) - b).norm() - radius > vmax * n) continue;
    ReachPlan plan;
    // One Markov policy (kAuto) for everyone: re-running it next cycle towards the same ball
    // position gives the same commands, so the count is what executing the plan takes.
    for (ReachMode m : {ReachMode::kAuto}) {
      if (reach_in_exactly(sp, type, s, b, m, ro, n, &plan)) {
        r.cycles = n;
        r.turns = plan.turns;
        r.dashes = plan.dashes;
        r.mode = m;
        r.ball_pos = b;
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
  for (std::size_t i = 0; i < players.size(); ++i) {
    const InterceptPlayer& p = players[i];
    results_[i] = intercept(sp, p.type ? *p.type : fallback, p.state, path_, opt, p.reach);
    if (p.self) self_ = static_cast<int>(i);
    const int c = results_[i].cycles;
    if (c < 0) continue;
    int& best = p.teammate || p.self ? fastest_teammate_ : fastest_opponent_;
    if (best < 0 || c < results_[best].cycles) best = static_cast<int>(i);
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
  for (const PlayerType& t : types) {
    const double a = t.real_speed_max(sp), b = best->real_speed_max(sp);
    if (a > b + 1e-9 || (a > b - 1e-9 && t.dash_power_rate * t.effort_max >
                                             best->dash_power_rate * best->effort_max))
      best = &t;
  }
  return *best;
}

}  // namespace parallax::physics
