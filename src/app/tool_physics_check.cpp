// parallax_physics_check MATCH_DIR: runs the step model against a recorded match (match.rcg.gz +
// match.rcl.gz) and prints, per kind of step, how many were checked and the largest error.
// Exit status 1 when any step falls outside the server's noise bounds, 2 on bad input.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "physics/log_check.h"

namespace {
std::string find_file(const std::filesystem::path& dir, const std::string& stem) {
  for (const char* ext : {".gz", ""}) {
    const auto p = dir / (stem + ext);
    if (std::filesystem::exists(p)) return p.string();
  }
  return {};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " MATCH_DIR [--verbose]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const bool verbose = argc > 2 && std::string(argv[2]) == "--verbose";
  const std::string rcg_path = find_file(dir, "match.rcg"), rcl_path = find_file(dir, "match.rcl");
  if (rcg_path.empty() || rcl_path.empty()) {
    std::cerr << "no match.rcg(.gz) / match.rcl(.gz) in " << dir << "\n";
    return 2;
  }
  std::string err;
  const auto rcg = parallax::replay::read_rcg(rcg_path, &err);
  if (!rcg) {
    std::cerr << err << "\n";
    return 2;
  }
  const auto rcl = parallax::replay::read_rcl(rcl_path, &err);
  if (!rcl) {
    std::cerr << err << "\n";
    return 2;
  }
  const auto report = parallax::physics::check_match(*rcg, *rcl);
  std::cout << "match: " << dir.string() << "\n" << parallax::physics::format_report(report);
  const long bad = report.total_out_of_bounds();
  if (bad > 0 || verbose) {
    for (const auto& v : report.violations) std::cout << "  out of bounds: " << v << "\n";
  }
  std::cout << (bad == 0 ? "OK: every checked step is inside the noise bounds\n"
                         : "FAIL: " + std::to_string(bad) + " steps outside the noise bounds\n");
  return bad == 0 ? 0 : 1;
}
