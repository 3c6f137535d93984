#include "agent/message_recorder.h"

#include <filesystem>
#include <iostream>

namespace parallax::agent {

void MessageRecorder::open(const std::string& suffix) {
  if (!enabled() || out_.is_open()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const std::string path = dir_ + "/" + team_ + "-" + suffix + ".ocl";
  out_.open(path, std::ios::out | std::ios::trunc);
  if (!out_) {
    std::cerr << "warning: cannot record to " << path << "\n";
    dir_.clear();
    return;
  }
  for (const auto& l : pending_) out_ << l << '\n';
  pending_.clear();
}

void MessageRecorder::record(std::string_view line) {
  if (!enabled()) return;
  // One message per line: a stray newline inside a datagram must not split it.
  std::string clean(line);
  for (char& c : clean)
    if (c == '\n' || c == '\r') c = ' ';
  if (out_.is_open()) out_ << clean << '\n';
  else if (pending_.size() < 10000) pending_.push_back(std::move(clean));
}

void MessageRecorder::flush() {
  if (out_.is_open()) out_.flush();
}

}  // namespace parallax::agent
