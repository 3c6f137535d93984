// One view-policy decision (plan over the three widths, then the focus) with the ball and 21
// players around the observer, errors from fresh to stale: what look_commands adds per cycle.
#include <benchmark/benchmark.h>

#include <random>

#include "tactics/view_policy.h"

namespace {

using parallax::tactics::ViewTarget;

std::vector<std::vector<ViewTarget>> scenes(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-40, 40), sig(0.1, 6.0), w(0.3, 4.0);
  std::vector<std::vector<ViewTarget>> out;
  for (int k = 0; k < n; ++k) {
    std::vector<ViewTarget> t;
    ViewTarget b;
    b.ball = b.required = true;
    b.pos = {pos(rng) * 0.5, pos(rng) * 0.5};
    b.vel = {0.5, 0.2};
    b.sigma = 0.3;
    b.weight = 10;
    t.push_back(b);
    for (int i = 0; i < 21; ++i) {
      ViewTarget p;
      p.pos = {pos(rng), pos(rng)};
      p.sigma = sig(rng);
      p.weight = w(rng);
      t.push_back(p);
    }
    out.push_back(t);
  }
  return out;
}

void BM_ViewPolicy(benchmark::State& state) {
  const auto all = scenes(200);
  parallax::tactics::ViewSetup setup;
  std::size_t k = 0;
  for (auto _ : state) {
    setup.cycles_since_see = static_cast<int>(k % 3);
    const auto& t = all[k++ % all.size()];
    const auto plan = parallax::tactics::plan_view(setup, t);
    const auto f = parallax::tactics::choose_focus(setup.self, plan.neck, parallax::tactics::view_half_angle(plan.width), t);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_ViewPolicy)->Unit(benchmark::kMicrosecond);

}  // namespace
