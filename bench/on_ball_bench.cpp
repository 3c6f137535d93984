// One full on-ball decision (the candidates, their ball races and the chain search) in crowded
// situations: the holder in midfield or in their half with 10 teammates and 11 opponents within
// 25 m, some opponents unseen for a while (their regions grown). Besides Google Benchmark's
// mean, the counters give the median and p99 of single decisions over the scene set, in the
// thread's CPU time (so that a match running beside it does not inflate them) and in wall time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <random>
#include <vector>

#include "tactics/chain_search.h"

namespace {

using namespace parallax;
using tactics::Vec2;

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

struct Scene {
  tactics::RaceField field;
  tactics::HolderState root;
};

std::vector<Scene> make_scenes(const rcss::ServerParams& sp, const tactics::RunProfile& run,
                               const rcss::PlayerType& type, int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), hx(-20.0, 35.0), hy(-25.0, 25.0);
  std::vector<Scene> scenes(static_cast<std::size_t>(n));
  for (Scene& s : scenes) {
    s.field.sp = &sp;
    s.field.kick_noise = 0.05;
    s.field.ball_error = 0.1;
    const Vec2 me(hx(rng), hy(rng));
    for (int i = 0; i < 22; ++i) {
      tactics::RacePlayer p;
      const bool mate = i < 11;
      p.pos = i == 0 ? me : Vec2(std::clamp(me.x() + 25.0 * u(rng), -51.0, 51.0), std::clamp(me.y() + 22.0 * u(rng), -33.0, 33.0));
      if (!mate && i < 15) p.pos = me + Vec2(4.0 * u(rng), 4.0 * u(rng));  // some close to the holder
      p.vel = Vec2(0.3 * u(rng), 0.3 * u(rng));
      if (u(rng) > -0.3) p.body = 180.0 * u(rng);
      p.run = &run;
      p.control = type.kickable_area(sp);
      p.teammate = mate;
      p.self = i == 0;
      p.goalie = i == 11;
      if (p.goalie) p.pos = Vec2(49.0, 2.0 * u(rng));
      p.uncertainty = mate ? 0.2 : (u(rng) > 0.5 ? 3.0 : 0.4);
      p.unum = i % 11 + 1;
      s.field.players.push_back(p);
    }
    s.root.holder = 0;
    s.root.body = s.field.players[0].body.value_or(0.0);
    s.root.ball = me + geom::polar(0.6, s.root.body.value_or(0.0));
    s.root.kick_accel = 1.8 + 0.8 * (u(rng) + 1.0) / 2.0;
    s.root.offside_x = me.x() + 15.0;
  }
  return scenes;
}

void BM_OnBallDecision(benchmark::State& state) {
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  const tactics::RunProfile run(sp, type);
  const auto scenes = make_scenes(sp, run, type, 200);
  std::vector<double> cpu, wall;
  std::size_t k = 0;
  double evaluated = 0;
  for (auto _ : state) {
    const Scene& s = scenes[k++ % scenes.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_us();
    auto r = tactics::search_chain(s.field, s.root);
    cpu.push_back(thread_cpu_us() - c0);
    wall.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    evaluated += r.evaluated;
    benchmark::DoNotOptimize(r);
  }
  if (!cpu.empty()) {
    state.counters["cpu_median_us"] = percentile(cpu, 0.5);
    state.counters["cpu_p99_us"] = percentile(cpu, 0.99);
    state.counters["wall_median_us"] = percentile(wall, 0.5);
    state.counters["wall_p99_us"] = percentile(wall, 0.99);
    state.counters["evaluated"] = evaluated / static_cast<double>(cpu.size());
  }
}
BENCHMARK(BM_OnBallDecision)->Unit(benchmark::kMicrosecond);

}  // namespace
