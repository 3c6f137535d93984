// The goalie's per-cycle geometry: the guard spot near the goal (a search over a depth band and
// the goal mouth) and a save plan against a shot (reach simulations along the ball's path).
#include <benchmark/benchmark.h>

#include "tactics/goalie_geometry.h"

namespace {

using namespace parallax;
using tactics::Vec2;

// One cycle's guard: both ways he may face, for balls across the shooting range.
void BM_MinimaxGuard(benchmark::State& state) {
  const rcss::ServerParams sp;
  const tactics::GoalieReachTable table(sp, rcss::default_player_type(sp), 1.1);
  double x = -45.0, y = -15.0;
  for (auto _ : state) {
    y = y > 15.0 ? -15.0 : y + 0.37;
    x = x > -25.0 ? -45.0 : x + 0.23;
    benchmark::DoNotOptimize(tactics::minimax_guard(Vec2(x, y), 90.0, table));
    benchmark::DoNotOptimize(tactics::minimax_guard(Vec2(x, y), -90.0, table));
  }
}
BENCHMARK(BM_MinimaxGuard);

void BM_GoalieReachTable(benchmark::State& state) {
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  for (auto _ : state) benchmark::DoNotOptimize(tactics::GoalieReachTable(sp, type, 1.1));
}
BENCHMARK(BM_GoalieReachTable);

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
