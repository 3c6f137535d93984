// The match report over several analysed matches: JSON for scripts and a text table for the
// terminal, each figure per match and its mean with a 95 % Student-t interval over the matches.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/match_analysis.h"

namespace parallax::analysis {

struct MeanCi {
  double mean = 0.0;
  std::optional<double> ci95;  // half width; none with fewer than two values
  int n = 0;
};
MeanCi mean_ci95(const std::vector<double>& values);

nlohmann::json team_json(const TeamStats& t);
nlohmann::json match_json(const MatchAnalysis& m);

// The figures aggregated per team name. With `focus` set, "opponents" aggregates the side facing
// that team in each match it played.
nlohmann::json report_json(const std::vector<MatchAnalysis>& matches, const std::string& focus);

// The terminal table: one row per match (both teams), then the means with intervals.
void print_report(std::ostream& out, const std::vector<MatchAnalysis>& matches, const std::string& focus);

}  // namespace parallax::analysis
