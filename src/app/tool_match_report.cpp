// parallax_match_report MATCH.rcg[.gz] ... [--team NAME] [--json OUT]: what happened in each match
// (possession, passes, dribbles, shots, goals and the touches before them, tackles, set plays,
// faults, per player) read from the server's game logs, with means and 95 % intervals over the
// matches. A log with a malformed or truncated line is refused, naming the file and the line; the
// other logs are still reported. Exit status: 0 all read, 1 some refused, 2 usage.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/match_analysis.h"
#include "analysis/report.h"
#include "replay/rcg_reader.h"

int main(int argc, char** argv) {
  using namespace parallax;
  std::vector<std::string> files;
  std::string team, json_out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--team" || a == "--json") && i + 1 < argc) {
      (a == "--team" ? team : json_out) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: " << argv[0] << " MATCH.rcg[.gz] ... [--team NAME] [--json OUT]\n";
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::cerr << "usage: " << argv[0] << " MATCH.rcg[.gz] ... [--team NAME] [--json OUT]\n";
    return 2;
  }
  std::vector<analysis::MatchAnalysis> matches;
  bool refused = false;
  for (const auto& f : files) {
    std::string err;
    const auto log = replay::read_rcg(f, &err);
    if (!log) {
      std::cerr << "match_report: " << err << "\n";
      refused = true;
      continue;
    }
    if (!log->problems.empty()) {
      for (const auto& p : log->problems) std::cerr << f << ":" << p.line << ": " << p.what << "\n";
      std::cerr << "match_report: " << f << " refused (" << log->problems.size()
                << " bad line(s)); its figures would be wrong\n";
      refused = true;
      continue;
    }
    matches.push_back(analysis::analyse(*log, f));
  }
  if (!matches.empty()) analysis::print_report(std::cout, matches, team);
  if (!json_out.empty()) {
    std::ofstream out(json_out);
    if (!out) {
      std::cerr << "match_report: cannot write " << json_out << "\n";
      return 1;
    }
    nlohmann::json rep = analysis::report_json(matches, team);
    if (!team.empty()) rep["team"] = team;
    out << rep.dump(1) << "\n";
  }
  return refused ? 1 : 0;
}
