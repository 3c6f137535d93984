// The intercept table for a full cycle: 22 players of mixed types against one ball, as the world
// model refreshes it every cycle. Run with --benchmark_repetitions to get a median.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "physics/intercept.h"

namespace {

using namespace parallax;

struct Scene {
  physics::BallState ball;
  std::vector<physics::InterceptPlayer> players;
};

std::vector<rcss::PlayerType> make_types(const rcss::ServerParams& sp) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<rcss::PlayerType> types(18, rcss::default_player_type(sp));
  for (int i = 1; i < 18; ++i) {
    const double d1 = -0.1 + 0.2 * u(rng), d2 = -0.0012 + 0.002 * u(rng);
    types[i].id = i;
    types[i].player_decay = 0.4 + d1;
    types[i].inertia_moment = 5.0 + 25.0 * d1;
    types[i].dash_power_rate = 0.006 + d2;
    types[i].kickable_margin = 0.6 + 0.2 * u(rng);
  }
  return types;
}

std::vector<Scene> make_scenes(const std::vector<rcss::PlayerType>& types, int n) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-50, 50), y(-32, 32), v(-1, 1), a(-180, 180);
  std::vector<Scene> scenes(n);
  for (Scene& s : scenes) {
    s.ball.pos = geom::Vec2(x(rng) * 0.8, y(rng) * 0.8);
    s.ball.vel = geom::polar(1.0 + 1.5 * (v(rng) + 1.0) / 2.0, a(rng));
    for (int i = 0; i < 22; ++i) {
      physics::InterceptPlayer p;
      p.state.pos = geom::Vec2(x(rng), y(rng));
      p.state.vel = geom::Vec2(0.3 * v(rng), 0.3 * v(rng));
      p.state.body = a(rng);
      p.type = &types[i % 11 == 0 ? 0 : 1 + (i % 17)];
      p.teammate = i < 11;
      p.self = i == 5;
      s.players.push_back(p);
    }
  }
  return scenes;
}

void BM_InterceptTable22(benchmark::State& state) {
  const rcss::ServerParams sp;
  const auto types = make_types(sp);
  const auto scenes = make_scenes(types, 64);
  physics::InterceptTable table;
  std::size_t k = 0;
  for (auto _ : state) {
    const Scene& s = scenes[k++ % scenes.size()];
    table.update(sp, s.ball, s.players);
    benchmark::DoNotOptimize(table.teammate_cycles());
  }
}
BENCHMARK(BM_InterceptTable22)->Unit(benchmark::kMicrosecond);

// As the decision runs it: only the opponents who may be the fastest raced.
void BM_InterceptTable22FastestOpponent(benchmark::State& state) {
  const rcss::ServerParams sp;
  const auto types = make_types(sp);
  const auto scenes = make_scenes(types, 64);
  physics::InterceptTable table;
  physics::InterceptOptions opt;
  opt.fastest_opponent_only = true;
  std::size_t k = 0;
  for (auto _ : state) {
    const Scene& s = scenes[k++ % scenes.size()];
    table.update(sp, s.ball, s.players, opt);
    benchmark::DoNotOptimize(table.opponent_cycles());
  }
}
BENCHMARK(BM_InterceptTable22FastestOpponent)->Unit(benchmark::kMicrosecond);

}  // namespace
