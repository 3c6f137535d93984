// The match report's JSON and table; see report.h.
#include "analysis/report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>

namespace parallax::analysis {

using nlohmann::json;

namespace {

// Student-t 97.5 % quantiles for 1..30 degrees of freedom.
constexpr double kT975[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                            2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                            2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};

double t975(int df) { return df <= 30 ? kT975[df - 1] : 1.96 + 2.5 / df; }

json vec(const Vec2& v) { return json::array({std::round(v.x() * 100) / 100, std::round(v.y() * 100) / 100}); }

json touch_json(const Touch& t) {
  return {{"time", t.time}, {"side", std::string(1, t.side)}, {"unum", t.unum},
          {"kind", to_string(t.kind)}, {"pos", vec(t.pos)}};
}

std::string side_str(char s) { return std::string(1, s); }

// The per-team fields that are aggregated (every number in team_json).
bool aggregated(const json& v) { return v.is_number(); }

}  // namespace

MeanCi mean_ci95(const std::vector<double>& values) {
  MeanCi r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / r.n;
  if (r.n >= 2) {
    double ss = 0;
    for (double v : values) ss += (v - r.mean) * (v - r.mean);
    r.ci95 = t975(r.n - 1) * std::sqrt(ss / (r.n - 1)) / std::sqrt(static_cast<double>(r.n));
  }
  return r;
}

json team_json(const TeamStats& t) {
  json j;
  j["name"] = t.name;
  j["goals"] = t.goals;
  j["possession"] = t.possession;
  j["territory_own"] = t.territory[0];
  j["territory_middle"] = t.territory[1];
  j["territory_attacking"] = t.territory[2];
  j["penalty_area_entries"] = t.penalty_area_entries;
  j["passes_attempted"] = t.passes_attempted;
  j["passes_completed"] = t.passes_completed;
  j["pass_completion"] = t.passes_attempted > 0 ? double(t.passes_completed) / t.passes_attempted : 0.0;
  j["passes_intercepted"] = t.passes_intercepted;
  j["passes_out"] = t.passes_out;
  j["passes_offside"] = t.passes_offside;
  j["passes_forward"] = t.passes_forward;
  j["passes_backward"] = t.passes_backward;
  j["through_passes"] = t.through_passes;
  j["pass_length_mean"] = t.pass_length_mean;
  j["possession_lost"] = t.possession_lost;
  j["dribbles"] = t.dribbles;
  j["dribbles_to_pass"] = t.dribbles_to_pass;
  j["dribbles_to_shot"] = t.dribbles_to_shot;
  j["dribbles_lost"] = t.dribbles_lost;
  j["dribbles_stopped"] = t.dribbles_stopped;
  j["shots"] = t.shots;
  j["shots_on_target"] = t.shots_on_target;
  j["shots_saved"] = t.shots_saved;
  j["shots_blocked"] = t.shots_blocked;
  j["shots_missed"] = t.shots_missed;
  j["shots_scored"] = t.shots_scored;
  j["tackles"] = t.tackles;
  j["tackles_won"] = t.tackles_won;
  j["tackles_lost"] = t.tackles_lost;
  j["tackles_kept"] = t.tackles_kept;
  j["fouls"] = t.fouls;
  j["offsides"] = t.offsides;
  j["free_kick_faults"] = t.free_kick_faults;
  j["back_passes"] = t.back_passes;
  j["catch_faults"] = t.catch_faults;
  j["set_play_timeouts"] = t.set_play_timeouts;
  j["catches"] = t.catches;
  j["unpressed"] = t.unpressed();
  j["free_attackers"] = t.free_attackers();
  j["holder_cycles"] = t.holder_cycles;
  j["unpressed_cycles"] = t.unpressed_cycles;
  j["attacker_cycles"] = t.attacker_cycles;
  j["free_attacker_cycles"] = t.free_attacker_cycles;
  j["yellow_cards"] = t.yellow_cards;
  j["red_cards"] = t.red_cards;
  j["set_plays"] = t.set_plays;
  json goals = json::array();
  for (const auto& g : t.goals_detail) {
    json chain = json::array();
    for (const auto& c : g.chain) chain.push_back(touch_json(c));
    goals.push_back({{"time", g.time}, {"scorer", g.scorer}, {"own_goal", g.own_goal},
                     {"shot_pos", vec(g.shot_pos)}, {"chain", chain}});
  }
  j["goals_detail"] = goals;
  json players = json::array();
  for (const auto& p : t.players)
    players.push_back({{"unum", p.unum}, {"type", p.type}, {"touches", p.touches}, {"passes", p.passes},
                       {"passes_completed", p.passes_completed}, {"shots", p.shots},
                       {"tackles", p.tackles}, {"tackles_won", p.tackles_won},
                       {"distance", std::round(p.distance * 10) / 10}, {"stamina_end", p.stamina_end}});
  j["players"] = players;
  return j;
}

json match_json(const MatchAnalysis& m) {
  json teams;
  teams["l"] = team_json(m.left);
  teams["r"] = team_json(m.right);
  teams["l"]["goals_against"] = m.right.goals;
  teams["r"]["goals_against"] = m.left.goals;
  teams["l"]["goal_difference"] = m.left.goals - m.right.goals;
  teams["r"]["goal_difference"] = m.right.goals - m.left.goals;
  teams["l"]["shots_against"] = m.right.shots;
  teams["r"]["shots_against"] = m.left.shots;
  json shots = json::array();
  for (const auto& s : m.shots)
    shots.push_back({{"time", s.time}, {"side", side_str(s.side)}, {"unum", s.unum}, {"pos", vec(s.pos)},
                     {"speed", s.speed}, {"cross_y", s.cross_y}, {"on_target", s.on_target},
                     {"result", to_string(s.result)}});
  json passes = json::array();
  for (const auto& p : m.passes)
    passes.push_back({{"time", p.time}, {"side", side_str(p.side)}, {"from", p.from}, {"to", p.to},
                      {"from_pos", vec(p.from_pos)}, {"to_pos", vec(p.to_pos)}, {"speed", p.speed},
                      {"result", to_string(p.result)}, {"through", p.through}});
  json dribbles = json::array();
  for (const auto& d : m.dribbles)
    dribbles.push_back({{"time", d.start_time}, {"end_time", d.end_time}, {"side", side_str(d.side)},
                        {"unum", d.unum}, {"start", vec(d.start)}, {"end", vec(d.end)},
                        {"kicks", d.kicks}, {"end_kind", to_string(d.end_kind)}});
  return {{"file", m.file},
          {"score", {{"l", m.score_left}, {"r", m.score_right}}},
          {"play_on_cycles", m.play_on_cycles},
          {"last_time", m.last_time},
          {"teams", teams},
          {"shots", shots},
          {"passes", passes},
          {"dribbles", dribbles},
          {"heat", {{"bins_x", kHeatBinsX}, {"bins_y", kHeatBinsY}, {"all", m.heat_all},
                    {"l", m.heat_left}, {"r", m.heat_right}}},
          {"warnings", m.warnings}};
}

json report_json(const std::vector<MatchAnalysis>& matches, const std::string& focus) {
  json out;
  out["matches"] = json::array();
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  for (const auto& m : matches) {
    json mj = match_json(m);
    for (const char* s : {"l", "r"}) {
      const json& t = mj["teams"][s];
      const std::string name = t["name"].get<std::string>();
      const json& opp = mj["teams"][std::string(s) == "l" ? "r" : "l"];
      std::vector<std::string> keys{name};
      if (!focus.empty() && opp["name"] == focus && name != focus) keys.push_back("opponents");
      for (const auto& key : keys)
        for (auto it = t.begin(); it != t.end(); ++it)
          if (aggregated(it.value())) values[key][it.key()].push_back(it.value().get<double>());
    }
    out["matches"].push_back(std::move(mj));
  }
  json agg = json::object();
  for (const auto& [team, fields] : values) {
    json tj;
    for (const auto& [field, v] : fields) {
      const MeanCi mc = mean_ci95(v);
      tj[field] = {{"mean", mc.mean}, {"ci95", mc.ci95 ? json(*mc.ci95) : json(nullptr)}, {"n", mc.n}};
    }
    agg[team] = tj;
  }
  out["aggregate"] = agg;
  return out;
}

void print_report(std::ostream& out, const std::vector<MatchAnalysis>& matches, const std::string& focus) {
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-15s %5s %5s %6s %9s %6s %5s %4s %5s %5s %5s %4s %4s %4s\n",
                "match", "team", "goals", "poss", "passes", "complete", "thru", "drib", "shot",
                "ontgt", "paent", "tackl", "offs", "fkf", "bkp");
  out << line;
  for (const auto& m : matches) {
    std::string file = m.file;
    if (file.size() > 28) file = "..." + file.substr(file.size() - 25);
    for (const TeamStats* t : {&m.left, &m.right}) {
      if (!focus.empty() && m.left.name != focus && m.right.name != focus) continue;
      const double comp = t->passes_attempted ? 100.0 * t->passes_completed / t->passes_attempted : 0.0;
      std::snprintf(line, sizeof line,
                    "%-28s %-15s %5d %4.0f%% %6d %8.0f%% %6d %5d %4d %5d %5d %2d/%-2d %4d %4d %4d\n",
                    file.c_str(), t->name.c_str(), t->goals, 100.0 * t->possession, t->passes_attempted,
                    comp, t->through_passes, t->dribbles, t->shots, t->shots_on_target,
                    t->penalty_area_entries, t->tackles_won, t->tackles, t->offsides,
                    t->free_kick_faults, t->back_passes);
      out << line;
      file.clear();
    }
    for (const auto& w : m.warnings) out << "  warning: " << w << "\n";
  }
  const json rep = report_json(matches, focus);
  out << "\nmeans over " << matches.size() << " match(es), 95 % interval (Student t):\n";
  const char* fields[] = {"goals", "goals_against", "possession", "pass_completion", "passes_attempted",
                          "shots", "shots_on_target", "shots_against", "penalty_area_entries",
                          "dribbles", "tackles_won", "tackles_kept", "offsides", "territory_attacking", "unpressed",
                          "free_attackers"};
  for (auto it = rep["aggregate"].begin(); it != rep["aggregate"].end(); ++it) {
    if (!focus.empty() && it.key() != focus && it.key() != "opponents") continue;
    out << "  " << it.key() << ":";
    for (const char* f : fields) {
      if (!it.value().contains(f)) continue;
      const json& v = it.value()[f];
      const std::string name = f;
      const double scale = name == "possession" || name == "pass_completion" || name == "territory_attacking" ||
                                   name == "unpressed" || name == "free_attackers"
                               ? 100.0
                               : 1.0;
      if (v["ci95"].is_null())
        std::snprintf(line, sizeof line, " %s %.2f", f, v["mean"].get<double>() * scale);
      else
        std::snprintf(line, sizeof line, " %s %.2f+-%.2f", f, v["mean"].get<double>() * scale,
                      v["ci95"].get<double>() * scale);
      out << line << (scale == 100.0 ? "%" : "") << ";";
    }
    out << "\n";
  }
}

}  // namespace parallax::analysis
