// Records every message a player receives, one per line as received, to DIR/TEAM-N.ocl (the
// coach to DIR/TEAM-coach.ocl): librcsc's offline-client log format, replayable like shared/data.
#pragma once

#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace parallax::agent {

class MessageRecorder {
 public:
  // An empty dir disables recording.
  MessageRecorder(std::string dir, std::string team) : dir_(std::move(dir)), team_(std::move(team)) {}

  bool enabled() const { return !dir_.empty(); }
  // The file name is known only after the init reply: messages before it are buffered.
  void open(const std::string& suffix);  // "7" or "coach"
  void record(std::string_view line);
  void flush();

 private:
  std::string dir_, team_;
  std::ofstream out_;
  std::vector<std::string> pending_;
};

}  // namespace parallax::agent
