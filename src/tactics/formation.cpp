#include "tactics/formation.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace parallax::tactics {

using geom::Vec2;

namespace {
constexpr double kMaxX = 52.0, kMaxY = 33.5;  // positions are kept this far inside the lines
}

std::optional<Formation> Formation::from_data(FormationData data, std::string& error) {
  if (data.samples.empty()) {
    error = "no samples";
    return std::nullopt;
  }
  Formation f;
  if (data.method == FormationMethod::kDelaunay) {
    std::vector<Vec2> balls;
    for (const auto& s : data.samples) balls.push_back(s.ball);
    f.tri_ = geom::Delaunay(std::move(balls));
    if (f.tri_.triangles().empty() && data.samples.size() >= 3) {
      error = "the sample ball positions all lie on one line";
      return std::nullopt;
    }
  }
  f.data_ = std::move(data);
  return f;
}

std::optional<Formation> Formation::load(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  auto data = parse_formation(ss.str(), error);
  if (!data) return std::nullopt;
  return from_data(std::move(*data), error);
}

Vec2 Formation::position(int unum, const Vec2& ball) const {
  const std::size_t i = index(unum);
  Vec2 p = data_.samples.front().players[i];
  if (data_.method == FormationMethod::kDelaunay) {
    p = tri_.locate(ball).blend([&](int j) { return data_.samples[static_cast<std::size_t>(j)].players[i]; });
  }
  return Vec2(std::clamp(p.x(), -kMaxX, kMaxX), std::clamp(p.y(), -kMaxY, kMaxY));
}

const char* file_name(Shape s) {
  switch (s) {
    case Shape::kBeforeKickOff: return "before-kick-off.conf";
    case Shape::kNormal: return "normal.conf";
    case Shape::kOffense: return "offense.conf";
    case Shape::kDefense: return "defense.conf";
    case Shape::kSetPlayOurs: return "setplay-our.conf";
    case Shape::kSetPlayTheirs: return "setplay-opp.conf";
    case Shape::kKickInOurs: return "kickin-our.conf";
    case Shape::kGoalKickOurs: return "goal-kick-our.conf";
    case Shape::kGoalKickTheirs: return "goal-kick-opp.conf";
    case Shape::kCount: break;
  }
  return "";
}

Shape shape_for(const rcss::PlayMode& mode, rcss::Side our_side, const Vec2& ball, int our_cycles, int their_cycles) {
  using K = rcss::PlayModeKind;
  switch (mode.kind) {
    case K::kBeforeKickOff:
    case K::kKickOff:
    case K::kGoal:
    case K::kFirstHalfOver:
    case K::kTimeOver:
    case K::kUnknown:
      return Shape::kBeforeKickOff;
    case K::kPlayOn:
    case K::kDropBall:
    case K::kPause:
    case K::kHumanJudge:
      if (their_cycles >= 0 && (our_cycles < 0 || their_cycles <= our_cycles - 2)) return Shape::kDefense;
      if (our_cycles >= 0 && (their_cycles < 0 || our_cycles <= their_cycles - 2)) return Shape::kOffense;
      return Shape::kNormal;
    default:
      break;
  }
  const std::optional<rcss::Side> owner = mode.ball_owner();
  const bool ours = owner && *owner == our_side;
  if (mode.kind == K::kGoalKick) return ours ? Shape::kGoalKickOurs : Shape::kGoalKickTheirs;
  // A free kick in a penalty area is the goalie's after his catch (or a fault of the other
  // side there): the shape of a goal kick.
  const bool in_our_area = ball.x() < -36.0 + 0.5 && std::fabs(ball.y()) < 20.16 + 0.5;
  const bool in_their_area = ball.x() > 36.0 - 0.5 && std::fabs(ball.y()) < 20.16 + 0.5;
  if (mode.kind == K::kGoalieCatchBall) return ours ? Shape::kGoalKickOurs : Shape::kGoalKickTheirs;
  if (mode.kind == K::kKickIn || mode.kind == K::kCornerKick) return ours ? Shape::kKickInOurs : Shape::kSetPlayTheirs;
  if (ours && in_our_area && mode.kind == K::kFreeKick) return Shape::kGoalKickOurs;
  if (!ours && in_their_area && mode.kind == K::kFreeKick) return Shape::kGoalKickTheirs;
  return ours ? Shape::kSetPlayOurs : Shape::kSetPlayTheirs;
}

std::optional<FormationSet> FormationSet::assemble(std::array<Formation, static_cast<std::size_t>(Shape::kCount)> shapes,
                                                   std::string& error) {
  FormationSet set;
  set.shapes_ = std::move(shapes);
  const Formation& normal = set.get(Shape::kNormal);
  if (normal.data().method != FormationMethod::kDelaunay) {
    error = std::string(file_name(Shape::kNormal)) + ": the normal formation must be DelaunayTriangulation";
    return std::nullopt;
  }
  int goalies = 0;
  for (int u = 1; u <= 11; ++u) goalies += normal.role(u) == Role::kGoalie;
  if (goalies != 1) {
    error = std::string(file_name(Shape::kNormal)) + ": exactly one role must be the goalie (type G)";
    return std::nullopt;
  }
  for (std::size_t s = 0; s < set.shapes_.size(); ++s) {
    const Formation& f = set.shapes_[s];
    if (f.data().method != FormationMethod::kDelaunay) continue;
    for (int u = 1; u <= 11; ++u)
      if ((f.role(u) == Role::kGoalie) != (normal.role(u) == Role::kGoalie)) {
        error = std::string(file_name(static_cast<Shape>(s))) + ": the goalie is not player " +
                std::to_string(set.goalie_unum()) + " as in " + file_name(Shape::kNormal);
        return std::nullopt;
      }
  }
  return set;
}

FormationSet FormationSet::builtin() {
  std::array<Formation, static_cast<std::size_t>(Shape::kCount)> shapes;
  std::string error;
  for (std::size_t s = 0; s < shapes.size(); ++s)
    shapes[s] = *Formation::from_data(builtin_formation_data(static_cast<Shape>(s)), error);
  return *assemble(std::move(shapes), error);
}

std::optional<FormationSet> FormationSet::load_dir(const std::string& dir, std::string& error) {
  std::array<Formation, static_cast<std::size_t>(Shape::kCount)> shapes;
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const std::string path = dir + "/" + file_name(static_cast<Shape>(s));
    std::string why;
    auto f = Formation::load(path, why);
    if (!f) {
      error = path + ": " + why;
      return std::nullopt;
    }
    shapes[s] = std::move(*f);
  }
  auto set = assemble(std::move(shapes), error);
  if (!set) error = dir + "/" + error;
  return set;
}

std::optional<FormationSet> FormationSet::load_or_builtin(const std::string& dir, std::string& error) {
  if (dir.empty()) return builtin();
  return load_dir(dir, error);
}

int FormationSet::goalie_unum() const {
  for (int u = 1; u <= 11; ++u)
    if (role(u) == Role::kGoalie) return u;
  return 1;
}

Vec2 FormationSet::kickoff_position(int unum, bool our_kickoff) const {
  Vec2 p = get(Shape::kBeforeKickOff).position(unum, Vec2::Zero());
  p.x() = std::min(p.x(), -0.5);
  if (!our_kickoff && p.norm() < 9.5) p = p.normalized() * 9.5;  // the centre circle is theirs
  if (!our_kickoff && p.x() > -0.5) p.x() = -0.5;
  return p;
}

}  // namespace parallax::tactics
