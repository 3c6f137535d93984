// Replays recorded .ocl files through the world model (exactly the live player's code, no
// network) and scores every cycle's estimates against the .rcg truth (denoising-notes.md).
#pragma once

#include <array>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "world/track_filter.h"

namespace parallax::replay {

struct ErrorStats {
  long n = 0;
  double mean = 0, median = 0, p90 = 0;
  double over5 = 0;  // share of errors above 5 m
};
ErrorStats summarize(std::vector<float> errors);

// Errors of one object class (self, ball, teammates, opponents), in metres.
struct ClassErrors {
  std::vector<float> seen, all, recent;
  std::array<std::vector<float>, 4> seen_bands;  // 0-10, 10-20, 20-40, 40+ m from the observer
  // Object-cycles there were to estimate (players: those on the pitch; near_ball: within 20 m
  // of the ball), so that all.size() / expected is the share the observer had an estimate of.
  long expected = 0;
  void append(const ClassErrors& o);
};
inline const char* kBandNames[4] = {"0-10", "10-20", "20-40", "40+"};
// "near_ball": the opponents within 20 m of the true ball, the ones the decisions need.
inline constexpr int kClassCount = 5;
inline const char* kClassNames[kClassCount] = {"self", "ball", "teammates", "opponents", "near_ball"};

struct EstimatorErrors {
  std::array<ClassErrors, kClassCount> classes;  // in kClassNames order
  void append(const EstimatorErrors& o);
};

struct ReplayOptions {
  std::vector<world::Estimator> estimators{world::Estimator::kBaseline, world::Estimator::kDenoiser};
  std::vector<std::string> sides{"left", "right"};
  int max_players_per_side = 11;  // the first N observer files of each side (sorted by number)
  bool use_commands = true;       // feed the .rcl commands to on_commands_sent, as live
  // Decode teammates' says with Parallax's codec (comm/), as a Parallax player does. Only for
  // Parallax's own recordings: another team's messages are not ours to decode.
  bool hear_says = false;
  int threads = 2;
  std::string dump_path;          // CSV side,unum,cycle,estimator,object,x,y when set
};

struct ReplayReport {
  long cycles = 0;  // play-on cycles in the truth
  int observers = 0;
  std::map<std::string, EstimatorErrors> estimators;  // "baseline", "denoiser"
};

// MATCH_DIR holds match.rcg(.gz), optionally match.rcl(.gz), left/*.ocl(.gz), right/*.ocl(.gz).
// Throws std::runtime_error when the truth cannot be read.
ReplayReport replay_match(const std::string& match_dir, const ReplayOptions& options);

const char* estimator_name(world::Estimator e);
void print_table(const ReplayReport& r, std::ostream& out);
void write_json(const ReplayReport& r, std::ostream& out);

}  // namespace parallax::replay
