// Text-log reader; see rcl_reader.h.
#include "replay/rcl_reader.h"

#include <cstdlib>

#include "replay/gz_line_reader.h"

namespace parallax::replay {

std::vector<rcss::SExp> split_commands(std::string_view d) {
  std::vector<rcss::SExp> out;
  std::size_t i = 0;
  while (i < d.size()) {
    while (i < d.size() && d[i] != '(') {
      if (d[i] != ' ' && d[i] != '\0' && d[i] != '\t' && d[i] != '\r' && d[i] != '\n') return out;
      ++i;
    }
    if (i >= d.size()) break;
    const std::size_t begin = i;
    int depth = 0;
    bool quoted = false;
    for (; i < d.size(); ++i) {
      const char c = d[i];
      if (c == '"') quoted = !quoted;
      if (quoted) continue;
      if (c == '(') ++depth;
      if (c == ')' && --depth == 0) break;
    }
    if (depth != 0) return out;
    ++i;
    rcss::SExpResult r = rcss::read_sexp(d.substr(begin, i - begin));
    if (!r.value) return out;
    out.push_back(std::move(*r.value));
  }
  return out;
}

std::optional<RclEntry> parse_rcl_line(std::string_view line) {
  const std::size_t comma = line.find(',');
  const std::size_t tab = line.find('\t');
  if (comma == std::string_view::npos || tab == std::string_view::npos || comma > tab) return std::nullopt;
  RclEntry e;
  e.time = std::atoi(std::string(line.substr(0, comma)).c_str());
  e.stoppage = std::atoi(std::string(line.substr(comma + 1, tab - comma - 1)).c_str());
  std::string_view rest = line.substr(tab + 1);
  if (rest.rfind("(referee ", 0) == 0) {
    e.source = RclEntry::Source::kReferee;
    e.text = std::string(rest);
    return e;
  }
  if (rest.rfind("Recv ", 0) != 0) return std::nullopt;
  rest.remove_prefix(5);
  const std::size_t colon = rest.find(": ");
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view who = rest.substr(0, colon);
  e.text = std::string(rest.substr(colon + 2));
  const std::size_t us = who.rfind('_');
  if (who == "Coach") {
    e.source = RclEntry::Source::kCoach;
  } else if (us != std::string_view::npos && who.substr(us + 1) == "Coach") {
    e.source = RclEntry::Source::kCoach;
    e.team = std::string(who.substr(0, us));
  } else if (us != std::string_view::npos) {
    e.team = std::string(who.substr(0, us));
    e.unum = std::atoi(std::string(who.substr(us + 1)).c_str());
    if (e.unum < 1 || e.unum > 11) return std::nullopt;
  } else {
    return std::nullopt;
  }
  e.commands = split_commands(e.text);
  return e;
}

std::optional<std::vector<RclEntry>> read_rcl(const std::string& path, std::string* error) {
  GzLineReader in(path);
  if (!in.is_open()) {
    if (error) *error = "cannot open " + path;
    return std::nullopt;
  }
  std::vector<RclEntry> out;
  std::string line;
  while (in.next(line)) {
    if (auto e = parse_rcl_line(line)) out.push_back(std::move(*e));
  }
  return out;
}

std::optional<double> command_number(const rcss::SExp& cmd, std::size_t i) {
  if (!cmd.is_list() || cmd.items.size() <= i + 1) return std::nullopt;
  return cmd.items[i + 1].number();
}

}  // namespace parallax::replay
