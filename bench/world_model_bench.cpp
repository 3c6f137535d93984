// One world-model update for a full cycle: sense_body plus a see with 22 players, the ball and
// flags, taken from the bundled sample (the busiest see in it), for both estimators.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "rcss/parser.h"
#include "replay/gz_line_reader.h"
#include "world/world_model.h"

namespace {

using namespace parallax;

struct Recording {
  std::vector<rcss::Message> prefix;  // everything before the chosen cycle
  rcss::Message sense_body, see;
};

Recording load() {
  Recording r;
  replay::GzLineReader in(std::string(PARALLAX_SOURCE_DIR) + "/data/sample/left/HeliosA-7.ocl.gz");
  std::vector<rcss::Message> all;
  std::string line;
  while (in.next(line))
    if (auto p = rcss::parse_message(line); p.message) all.push_back(*p.message);
  std::size_t best = 0, best_n = 0;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const auto* see = std::get_if<rcss::SeeMsg>(&all[i]);
    if (!see) continue;
    const std::size_t n = see->players.size() + (see->ball ? 1 : 0);
    if (n > best_n) best_n = n, best = i;
  }
  std::size_t sb = best;
  while (sb > 0 && !std::holds_alternative<rcss::SenseBodyMsg>(all[sb])) --sb;
  r.prefix.assign(all.begin(), all.begin() + sb);
  r.sense_body = all[sb];
  r.see = all[best];
  return r;
}

void BM_WorldModelCycle(benchmark::State& state) {
  static const Recording rec = load();
  world::WorldModelConfig cfg;
  cfg.estimator = state.range(0) ? world::Estimator::kDenoiser : world::Estimator::kBaseline;
  world::WorldModel base("HeliosA", cfg);
  for (const auto& m : rec.prefix) base.on_message(m);
  for (auto _ : state) {
    state.PauseTiming();
    world::WorldModel wm = base;
    state.ResumeTiming();
    wm.on_message(rec.sense_body);
    wm.on_message(rec.see);
    benchmark::DoNotOptimize(wm.ball().pos);
  }
  state.SetLabel(state.range(0) ? "denoiser" : "baseline");
}
BENCHMARK(BM_WorldModelCycle)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
