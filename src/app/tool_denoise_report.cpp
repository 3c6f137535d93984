// parallax_denoise_report MATCH_DIR [JSON_OUT]: replays every recorded player of a match through
// the world model with both estimators and prints (and writes) the accuracy against the truth.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "replay/denoise_replay.h"

int main(int argc, char** argv) {
  using namespace parallax;
  if (argc < 2) {
    std::cerr << "usage: parallax_denoise_report MATCH_DIR [JSON_OUT]\n"
                 "  env DUMP=FILE writes every scored estimate as side,unum,cycle,estimator,object,x,y\n"
                 "  env PLAYERS=N replays only the first N players of each side\n"
                 "  env ESTIMATOR=baseline|denoiser replays with that estimator only\n"
                 "  env HEAR=1 applies teammates' says (Parallax's own recordings only)\n";
    return 2;
  }
  replay::ReplayOptions opt;
  if (const char* d = std::getenv("DUMP")) opt.dump_path = d;
  if (const char* p = std::getenv("PLAYERS")) opt.max_players_per_side = std::max(1, std::atoi(p));
  if (const char* e = std::getenv("ESTIMATOR")) {
    const std::string s = e;
    if (s == "baseline") opt.estimators = {world::Estimator::kBaseline};
    if (s == "denoiser") opt.estimators = {world::Estimator::kDenoiser};
  }
  if (const char* h = std::getenv("HEAR")) opt.hear_says = std::string(h) == "1";
  opt.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  try {
    const auto report = replay::replay_match(argv[1], opt);
    replay::print_table(report, std::cout);
    if (argc >= 3) {
      std::ofstream out(argv[2]);
      replay::write_json(report, out);
      if (!out) {
        std::cerr << "cannot write " << argv[2] << "\n";
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "denoise_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
