// Where the recorded matches live for tests: ../shared/data beside the checkout, or
// $PARALLAX_SHARED_DATA. Tests that need them skip, saying so, when they are absent.
#pragma once

#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace parallax::test {

inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("PARALLAX_SHARED_DATA")) return env;
  return std::filesystem::path(PARALLAX_SOURCE_DIR) / ".." / "shared" / "data";
}

// Every .ocl(.gz) file under the shared data folder, sorted.
inline std::vector<std::filesystem::path> all_ocl_files() {
  std::vector<std::filesystem::path> files;
  const auto dir = shared_data_dir();
  if (!std::filesystem::exists(dir)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".ocl") != std::string::npos) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace parallax::test
