// One world-model update for a full cycle: sense_body plus a see with the ball, flags and all 21
// other players (22 on the field with the observer). The see comes from a recorded match in
// ../shared/data (PARALLAX_SHARED_DATA overrides) when it is there: the see with the most objects
// among match-01's left players; without it, the busiest see of the bundled sample (18 players).
// The label says how many players the benchmarked see holds. Arg 2 is the denoiser after
// (ok gaussian_see): the same see read as gaussian samples (likelihood-weighted regions).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "rcss/parser.h"
#include "replay/gz_line_reader.h"
#include "world/world_model.h"

namespace {

using namespace parallax;

struct Recording {
  std::string team;
  std::vector<rcss::Message> prefix;  // everything before the chosen cycle
  rcss::Message sense_body, see;
  std::size_t players = 0;
};

std::vector<rcss::Message> read_all(const std::string& file) {
  replay::GzLineReader in(file);
  std::vector<rcss::Message> all;
  std::string line;
  while (in.next(line))
    if (auto p = rcss::parse_message(line); p.message) all.push_back(*p.message);
  return all;
}

// The see with the most players (then the ball) in `all`; 0 when there is none.
std::size_t busiest_see(const std::vector<rcss::Message>& all, std::size_t& score) {
  std::size_t best = 0;
  score = 0;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const auto* see = std::get_if<rcss::SeeMsg>(&all[i]);
    if (!see) continue;
    const std::size_t n = 2 * see->players.size() + (see->ball ? 1 : 0);
    if (n > score) score = n, best = i;
  }
  return best;
}

std::vector<std::string> candidate_files() {
  namespace fs = std::filesystem;
  const char* env = std::getenv("PARALLAX_SHARED_DATA");
  const fs::path data = env ? fs::path(env) : fs::path(PARALLAX_SOURCE_DIR) / ".." / "shared" / "data";
  std::vector<std::string> files;
  for (int n = 1; n <= 11; ++n) {
    const fs::path f = data / "match-01" / "left" / ("HeliosA-" + std::to_string(n) + ".ocl.gz");
    if (fs::exists(f)) files.push_back(f.string());
  }
  if (files.empty()) files.push_back(std::string(PARALLAX_SOURCE_DIR) + "/data/sample/left/HeliosA-7.ocl.gz");
  return files;
}

Recording load() {
  Recording r;
  std::size_t best_score = 0;
  for (const auto& file : candidate_files()) {
    std::vector<rcss::Message> all = read_all(file);
    std::size_t score = 0;
    const std::size_t best = busiest_see(all, score);
    if (score <= best_score) continue;
    best_score = score;
    std::size_t sb = best;
    while (sb > 0 && !std::holds_alternative<rcss::SenseBodyMsg>(all[sb])) --sb;
    r.team = "HeliosA";
    r.prefix.assign(all.begin(), all.begin() + sb);
    r.sense_body = all[sb];
    r.see = all[best];
    r.players = std::get<rcss::SeeMsg>(r.see).players.size();
    if (r.players >= 21 && std::get<rcss::SeeMsg>(r.see).ball) break;  // a full field: enough
  }
  return r;
}

void BM_WorldModelCycle(benchmark::State& state) {
  static const Recording rec = load();
  world::WorldModelConfig cfg;
  cfg.estimator = state.range(0) ? world::Estimator::kDenoiser : world::Estimator::kBaseline;
  world::WorldModel base(rec.team, cfg);
  for (const auto& m : rec.prefix) base.on_message(m);
  if (state.range(0) == 2) base.on_message(*rcss::parse_message("(ok gaussian_see)").message);
  for (auto _ : state) {
    state.PauseTiming();
    world::WorldModel wm = base;
    state.ResumeTiming();
    wm.on_message(rec.sense_body);
    wm.on_message(rec.see);
    benchmark::DoNotOptimize(wm.ball().pos);
  }
  const char* names[] = {"baseline", "denoiser", "denoiser, gaussian_see"};
  state.SetLabel(std::string(names[state.range(0)]) + ", see with " +
                 std::to_string(rec.players + 1) + " players on the field");
}
BENCHMARK(BM_WorldModelCycle)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->Iterations(400)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
