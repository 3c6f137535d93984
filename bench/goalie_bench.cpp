// The goalie's per-cycle geometry: the guard spot near the goal (a search over a depth band and
// the goal mouth) and a save plan against a shot (reach simulations along the ball's path).
#include <benchmark/benchmark.h>

#include "tactics/goalie_geometry.h"

namespace {

using namespace parallax;
using tactics::Vec2;

void BM_MinimaxGuardPoint(benchmark::State& state) {
  double y = -10.0;
  for (auto _ : state) {
    y = y > 10.0 ? -10.0 : y + 0.37;
    benchmark::DoNotOptimize(tactics::minimax_guard_point(Vec2(-40.0, y)));
  }
}
BENCHMARK(BM_MinimaxGuardPoint);

void BM_PlanSave(benchmark::State& state) {
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  const Vec2 from(-40.3, 0.66);
  const auto shot = tactics::predict_shot(sp, from, (Vec2(-52.5, 4.5) - from).normalized() * 2.9);
  physics::PlayerState g;
  g.pos = Vec2(-49.5, 0.3);
  g.body = 90.0;
  for (auto _ : state) benchmark::DoNotOptimize(tactics::plan_save(sp, type, g, *shot));
}
BENCHMARK(BM_PlanSave);

}  // namespace
