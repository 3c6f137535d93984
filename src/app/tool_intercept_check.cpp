// parallax_intercept_check: did our players reach the ball when they said they would?
// Reads the players' logs ("event TEAM-N intercept time T predicted P", written when an intercept
// starts) and the match's .rcg truth: an intercept succeeds when the ball is within that player's
// kickable area by show T+P+1, and it counts only when no other player reached the ball first
// and play stayed on.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>

#include "replay/rcg_reader.h"

using namespace parallax;

namespace {

struct Event {
  int unum, time, predicted;
};

bool touching(const replay::RcgLog& log, const replay::RcgShow& s, const replay::RcgPlayer& p) {
  if (!p.enabled()) return false;
  const double reach = log.type_of(p).kickable_area(log.server);
  return geom::dist(p.pos, s.ball.pos) <= reach || p.has(replay::state_bit::kCatch);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: parallax_intercept_check MATCH.rcg TEAM LOGDIR\n";
    return 2;
  }
  std::string error;
  const auto log = replay::read_rcg(argv[1], &error);
  if (!log) {
    std::cerr << "intercept_check: " << error << "\n";
    return 2;
  }
  const std::string team = argv[2];
  const char side = log->team_left == team ? 'l' : log->team_right == team ? 'r' : 0;
  if (!side) {
    std::cerr << "intercept_check: team " << team << " is not in the log\n";
    return 2;
  }
  std::map<int, const replay::RcgShow*> play_on;  // time -> first show of that time in play_on
  for (const auto& s : log->shows)
    if (s.stoppage_index == 0 && s.playmode.kind == rcss::PlayModeKind::kPlayOn) play_on[s.time] = &s;

  std::vector<Event> events;
  const std::regex line_re("event " + team + "-(\\d+) intercept time (\\d+) predicted (-?\\d+)");
  for (const auto& f : std::filesystem::directory_iterator(argv[3])) {
    std::ifstream in(f.path());
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, line_re))
        events.push_back({std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3])});
  }
  int ok = 0, late = 0, excluded = 0;
  std::map<int, int> late_by;  // cycles later than predicted+1
  for (const Event& e : events) {
    if (e.predicted < 0) {
      ++excluded;
      continue;
    }
    const int me = replay::RcgShow::index(side, e.unum);
    const int deadline = e.time + e.predicted + 1;
    bool decided = false;
    for (int t = e.time; t <= deadline + 20 && !decided; ++t) {
      const auto it = play_on.find(t);
      if (it == play_on.end()) {  // play stopped: not a fair test
        ++excluded;
        decided = true;
        break;
      }
      const replay::RcgShow& s = *it->second;
      if (touching(*log, s, s.players[static_cast<std::size_t>(me)])) {
        if (t <= deadline) ++ok;
        else {
          ++late;
          ++late_by[t - deadline];
        }
        decided = true;
        break;
      }
      for (std::size_t k = 0; k < s.players.size(); ++k) {
        if (static_cast<int>(k) != me && touching(*log, s, s.players[k])) {
          ++excluded;  // someone else reached it first
          decided = true;
          break;
        }
      }
    }
    if (!decided) ++late;
  }
  const int counted = ok + late;
  std::printf("intercepts: %zu logged, %d counted, %d excluded (someone else first or play stopped)\n",
              events.size(), counted, excluded);
  std::printf("reached within predicted+1: %d of %d (%.1f %%)\n", ok, counted,
              counted ? 100.0 * ok / counted : 0.0);
  for (const auto& [d, n] : late_by) std::printf("  late by %d: %d\n", d, n);
  return counted && ok >= 0.9 * counted ? 0 : 1;
}
