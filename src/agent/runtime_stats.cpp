#include "agent/runtime_stats.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <unistd.h>

namespace parallax::agent {

void RuntimeStats::on_cycle() {
  ++cycles_;
  if (cycles_ == 1) rss_first_kb_ = current_rss_kb();
  if (cycles_ == 100) rss_100_kb_ = current_rss_kb();
}

long RuntimeStats::current_rss_kb() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

long RuntimeStats::peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      long kb = 0;
      in >> kb;
      return kb;
    }
  }
  return 0;
}

namespace {
double percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}
}  // namespace

void RuntimeStats::on_decision(double think_ms, bool body_sent, bool play_on, double cpu_ms, bool on_ball) {
  think_ms_.push_back(static_cast<float>(think_ms));
  cpu_ms_.push_back(static_cast<float>(cpu_ms));
  if (on_ball) on_ball_ms_.push_back(static_cast<float>(think_ms));
  if (body_sent) ++body_commands_;
  if (play_on) {
    ++play_on_decisions_;
    if (!body_sent) ++play_on_without_body_;
  }
}

double RuntimeStats::think_percentile(double q) const { return percentile(think_ms_, q); }
double RuntimeStats::cpu_percentile(double q) const { return percentile(cpu_ms_, q); }
double RuntimeStats::on_ball_percentile(double q) const { return percentile(on_ball_ms_, q); }

double RuntimeStats::think_max() const {
  return think_ms_.empty() ? 0.0 : *std::max_element(think_ms_.begin(), think_ms_.end());
}

void RuntimeStats::print(std::ostream& out, const std::string& who) const {
  out << std::fixed << std::setprecision(3) << "stats " << who << ": cycles " << cycles_
      << ", decisions " << think_ms_.size() << ", body commands " << body_commands_
      << ", play_on cycles " << play_on_decisions_ << ", play_on cycles without body command "
      << play_on_without_body_ << ", think ms median " << think_percentile(0.5) << " p99 "
      << think_percentile(0.99) << " max " << think_max() << ", unparsed messages "
      << parse_failures_ << ", server errors " << server_errors_ << ", rss kB first cycle "
      << rss_first_kb_ << " cycle 100 " << rss_100_kb_ << " exit " << current_rss_kb() << " peak "
      << peak_rss_kb() << ", think cpu ms median " << cpu_percentile(0.5) << " p99 " << cpu_percentile(0.99)
      << ", on-ball decisions " << on_ball_decisions() << " think ms median " << on_ball_percentile(0.5)
      << " p99 " << on_ball_percentile(0.99) << "\n";
}

}  // namespace parallax::agent
