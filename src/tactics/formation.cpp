#include "tactics/formation.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace parallax::tactics {

using geom::Vec2;

namespace {
std::optional<Role> parse_role(const std::string& s) {
  if (s == "goalie") return Role::kGoalie;
  if (s == "defender") return Role::kDefender;
  if (s == "midfielder") return Role::kMidfielder;
  if (s == "forward") return Role::kForward;
  return std::nullopt;
}

const char* kDefaultFormation = R"(
1  goalie      -50.0   0.0  -50.0   0.0  0.00 0.00  -51.0 -47.0
2  defender    -15.0  -4.5  -16.0  -6.0  0.45 0.30  -44.0  10.0
3  defender    -15.0   4.5  -16.0   6.0  0.45 0.30  -44.0  10.0
4  defender    -13.0 -15.0  -14.0 -18.0  0.45 0.40  -43.0  15.0
5  defender    -13.0  15.0  -14.0  18.0  0.45 0.40  -43.0  15.0
6  midfielder  -10.0   0.0   -6.0   0.0  0.55 0.40  -38.0  25.0
7  midfielder   -5.0 -12.0    0.0 -12.0  0.60 0.50  -30.0  32.0
8  midfielder   -5.0  12.0    0.0  12.0  0.60 0.50  -30.0  32.0
9  forward     -1.0 -18.0   12.0 -17.0  0.60 0.55  -15.0  44.0
10 forward     -0.5   0.0   14.0   0.0  0.60 0.55  -15.0  45.0
11 forward     -1.0  18.0   12.0  17.0  0.60 0.55  -15.0  44.0
)";
}  // namespace

Formation Formation::default_formation() {
  std::string error;
  return *parse(kDefaultFormation, error);
}

std::optional<Formation> Formation::parse(const std::string& text, std::string& error) {
  Formation f;
  std::array<bool, 12> seen{};
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    int unum = 0;
    std::string role;
    FormationSlot s;
    if (!(ls >> unum)) continue;  // blank or comment line
    if (!(ls >> role >> s.kickoff.x() >> s.kickoff.y() >> s.home.x() >> s.home.y() >>
          s.follow.x() >> s.follow.y() >> s.min_x >> s.max_x)) {
      error = "line " + std::to_string(line_no) + ": expected 10 fields";
      return std::nullopt;
    }
    const auto r = parse_role(role);
    if (!r || unum < 1 || unum > 11) {
      error = "line " + std::to_string(line_no) + ": bad number or role";
      return std::nullopt;
    }
    s.role = *r;
    f.slots_[unum] = s;
    seen[unum] = true;
  }
  for (int u = 1; u <= 11; ++u) {
    if (!seen[u]) {
      error = "no line for player " + std::to_string(u);
      return std::nullopt;
    }
  }
  return f;
}

std::optional<Formation> Formation::load(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), error);
}

Vec2 Formation::position(int unum, const Vec2& ball) const {
  const FormationSlot& s = slot(unum);
  Vec2 p(s.home.x() + s.follow.x() * ball.x(), s.home.y() + s.follow.y() * ball.y());
  p.x() = std::clamp(p.x(), s.min_x, s.max_x);
  p.y() = std::clamp(p.y(), -32.0, 32.0);
  return p;
}

Vec2 Formation::kickoff_position(int unum, bool our_kickoff) const {
  Vec2 p = slot(unum).kickoff;
  p.x() = std::min(p.x(), -0.5);
  if (!our_kickoff && p.norm() < 9.5) p = p.normalized() * 9.5;  // centre circle is theirs
  if (!our_kickoff && p.x() > -0.5) p.x() = -0.5;
  return p;
}

}  // namespace parallax::tactics
