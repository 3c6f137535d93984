// What a player measures about itself while playing, printed at exit: cycles, body commands,
// cycles without a body command in play-on, think time, messages it could not parse, and its
// resident memory (at the first cycle, after 100 cycles, at exit, and the peak) to show it stays
// flat over a match.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace parallax::agent {

class RuntimeStats {
 public:
  void on_cycle();
  // think_ms is wall time (what the server waits for); cpu_ms the process's CPU time over the
  // same span (their difference is time spent waiting for a core); on_ball: the ball was
  // kickable, the cycles the chain search runs.
  void on_decision(double think_ms, bool body_sent, bool play_on, double cpu_ms = 0.0,
                   bool on_ball = false);
  void on_parse_failure() { ++parse_failures_; }
  void on_server_error() { ++server_errors_; }

  long cycles() const { return cycles_; }
  long body_commands() const { return body_commands_; }
  long play_on_cycles() const { return play_on_decisions_; }
  long play_on_without_body() const { return play_on_without_body_; }
  long parse_failures() const { return parse_failures_; }
  long server_errors() const { return server_errors_; }
  // Think-time percentile in milliseconds (0 when nothing was measured).
  double think_percentile(double q) const;
  double think_max() const;
  double cpu_percentile(double q) const;
  // Wall think time over the cycles with the ball kickable, and how many there were.
  double on_ball_percentile(double q) const;
  long on_ball_decisions() const { return static_cast<long>(on_ball_ms_.size()); }

  // Resident set size in kB, from /proc/self (0 where that is unavailable).
  static long current_rss_kb();
  static long peak_rss_kb();
  long rss_first_cycle_kb() const { return rss_first_kb_; }
  long rss_cycle100_kb() const { return rss_100_kb_; }

  void print(std::ostream& out, const std::string& who) const;

 private:
  long cycles_ = 0, body_commands_ = 0, play_on_decisions_ = 0, play_on_without_body_ = 0;
  long parse_failures_ = 0, server_errors_ = 0;
  long rss_first_kb_ = 0, rss_100_kb_ = 0;
  std::vector<float> think_ms_, cpu_ms_, on_ball_ms_;
};

}  // namespace parallax::agent
