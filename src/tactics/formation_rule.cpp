// Parallax's own formations (a 4-3-3), as the samples the shipped files in formations/ hold:
// `parallax_formation write DIR` writes them, after which the files are what the players read
// and may be edited in fedit2. The rule behind the samples:
//   normal:   each role has a home spot for the ball at the centre and follows the ball's x and
//             y by its own fractions, within the x range of its role; field players keep out
//             of the goal area.
//   defense:  the same 3 m deeper (forwards 6 m), and 15 % closer to the ball's side; defenders
//             and midfielders goal-side of the ball (goal_side, 2 m more than in normal).
//   normal:   also goal-side of the ball (goal_side).
//   offense:  3 m further up (defenders 2 m), the forwards and the full-backs 8 % wider.
//   set plays: ours like offense (kick-ins and corners bring a midfielder nearer the ball);
//             theirs like defense (the decision keeps 9.15 m from the ball).
//   goal kicks and kick-offs: fixed spots.
#include <algorithm>
#include <cmath>

#include "tactics/formation.h"

namespace parallax::tactics {

using geom::Vec2;

namespace {

struct RoleRule {
  const char* name;
  Role type;
  RoleSide side;
  int pair;
  Vec2 home, follow;
  double min_x, max_x;
  Vec2 kickoff;
};

const RoleRule kRoles[11] = {
    {"Goalie", Role::kGoalie, RoleSide::kCentre, 0, {-50.0, 0.0}, {0.0, 0.0}, -51.0, -47.0, {-50.0, 0.0}},
    {"CenterBack", Role::kDefender, RoleSide::kLeft, 3, {-16.0, -6.0}, {0.45, 0.30}, -44.0, 10.0, {-15.0, -4.5}},
    {"CenterBack", Role::kDefender, RoleSide::kRight, 2, {-16.0, 6.0}, {0.45, 0.30}, -44.0, 10.0, {-15.0, 4.5}},
    {"SideBack", Role::kDefender, RoleSide::kLeft, 5, {-14.0, -18.0}, {0.45, 0.40}, -43.0, 15.0, {-13.0, -15.0}},
    {"SideBack", Role::kDefender, RoleSide::kRight, 4, {-14.0, 18.0}, {0.45, 0.40}, -43.0, 15.0, {-13.0, 15.0}},
    {"DefensiveHalf", Role::kMidfielder, RoleSide::kCentre, 0, {-6.0, 0.0}, {0.55, 0.40}, -38.0, 25.0, {-10.0, 0.0}},
    {"CentralHalf", Role::kMidfielder, RoleSide::kLeft, 8, {0.0, -12.0}, {0.60, 0.50}, -30.0, 32.0, {-5.0, -12.0}},
    {"CentralHalf", Role::kMidfielder, RoleSide::kRight, 7, {0.0, 12.0}, {0.60, 0.50}, -30.0, 32.0, {-5.0, 12.0}},
    {"SideForward", Role::kForward, RoleSide::kLeft, 11, {12.0, -17.0}, {0.60, 0.55}, -15.0, 44.0, {-1.0, -18.0}},
    {"CenterForward", Role::kForward, RoleSide::kCentre, 0, {14.0, 0.0}, {0.60, 0.55}, -15.0, 45.0, {-0.5, 0.0}},
    {"SideForward", Role::kForward, RoleSide::kRight, 9, {12.0, 17.0}, {0.60, 0.55}, -15.0, 44.0, {-1.0, 18.0}},
};

// Goal kicks: ours spreads the team to receive a short kick; theirs presses outside their area.
const Vec2 kGoalKickOurs[11] = {{-50, 0},  {-33, -11}, {-33, 11}, {-27, -26}, {-27, 26}, {-22, 0},
                                {-10, -15}, {-10, 15}, {6, -25},  {8, 0},     {6, 25}};
const Vec2 kGoalKickTheirs[11] = {{-50, 0}, {-6, -8}, {-6, 8}, {-3, -22}, {-3, 22}, {8, 0},
                                  {20, -12}, {20, 12}, {32, -22}, {33, 0},  {32, 22}};

Vec2 normal_spot(const RoleRule& r, const Vec2& ball) {
  Vec2 p(r.home.x() + r.follow.x() * ball.x(), r.home.y() + r.follow.y() * ball.y());
  p.x() = std::clamp(p.x(), r.min_x, r.max_x);
  p.y() = std::clamp(p.y(), -32.0, 32.0);
  // Nobody but the goalie in the goal area (x < -47, |y| < 9.16): stand in front of it.
  if (r.type != Role::kGoalie && p.x() < -46.0 && std::fabs(p.y()) < 10.0) p.x() = -46.0;
  return p;
}

// Defenders and midfielders stay goal-side of the ball: x <= ball.x - gap, the gap by role (centre
// backs 5 m, full-backs 3, the defensive half 2, the central halves 0) plus `extra`, but not
// deeper than the role's floor (the back four the goal area's front, -46; the defensive half
// -44, the penalty spot's line; the central halves -41). The linear follow alone left the centre
// backs upfield of any ball deeper than x = -34.5 (-19 + 0.45 x = x), and the midfield 10 m
// upfield of a ball at our box: in matches HELIOS's wingers ran down to our goal line with all
// ten of ours behind the ball.
double goal_side(const RoleRule& r, double x, double ball_x, double extra) {
  if (r.type != Role::kDefender && r.type != Role::kMidfielder) return x;
  const bool centre_back = r.name == std::string("CenterBack");
  const bool side_back = r.name == std::string("SideBack");
  const bool holding = r.name == std::string("DefensiveHalf");
  const double gap = (centre_back ? 5.0 : side_back ? 3.0 : holding ? 2.0 : 0.0) + extra;
  const double floor = r.type == Role::kDefender ? -46.0 : holding ? -44.0 : -41.0;
  return std::min(x, std::max(floor, ball_x - gap));
}

Vec2 spot(Shape s, int unum, const Vec2& ball) {
  const RoleRule& r = kRoles[unum - 1];
  Vec2 p = normal_spot(r, ball);
  if (r.type == Role::kGoalie) return p;
  const bool wide = r.type == Role::kForward || r.name == std::string("SideBack");
  switch (s) {
    case Shape::kDefense:
    case Shape::kSetPlayTheirs:
      p.x() -= r.type == Role::kForward ? 6.0 : 3.0;
      p.y() += 0.15 * (ball.y() - p.y());
      p.x() = goal_side(r, p.x(), ball.x(), 2.0);
      break;
    case Shape::kNormal:
      p.x() = goal_side(r, p.x(), ball.x(), 0.0);
      break;
    case Shape::kOffense:
    case Shape::kSetPlayOurs:
    case Shape::kKickInOurs:
      p.x() += r.type == Role::kDefender ? 2.0 : 3.0;
      if (wide) p.y() *= 1.08;
      // A kick-in or corner: the central midfielder on the ball's side offers a short pass.
      if (s == Shape::kKickInOurs && r.name == std::string("CentralHalf") && (ball.y() < 0) == (r.side == RoleSide::kLeft))
        p += 0.4 * (ball - p);
      break;
    default:
      break;
  }
  p.x() = std::clamp(p.x(), -46.0, 50.0);
  p.y() = std::clamp(p.y(), -33.0, 33.0);
  return p;
}

double round2(double v) { return std::round(v * 100.0) / 100.0; }

}  // namespace

FormationData builtin_formation_data(Shape s) {
  FormationData f;
  for (int u = 1; u <= 11; ++u) {
    const RoleRule& r = kRoles[u - 1];
    f.roles[static_cast<std::size_t>(u - 1)] = FormationRole{r.name, r.type, r.side, r.pair};
  }
  auto fixed = [&](auto&& pos) {
    f.method = FormationMethod::kStatic;
    FormationSample sample;
    for (int u = 1; u <= 11; ++u) sample.players[static_cast<std::size_t>(u - 1)] = pos(u);
    f.samples.push_back(sample);
    // The editor writes Static roles as "Unknown"; the play reads roles from the normal file.
    for (auto& role : f.roles) role.type = RoleType::kUnknown;
  };
  if (s == Shape::kBeforeKickOff) {
    fixed([](int u) { return kRoles[u - 1].kickoff; });
    return f;
  }
  if (s == Shape::kGoalKickOurs) {
    fixed([](int u) { return kGoalKickOurs[u - 1]; });
    return f;
  }
  if (s == Shape::kGoalKickTheirs) {
    fixed([](int u) { return kGoalKickTheirs[u - 1]; });
    return f;
  }
  const double xs[] = {-54.5, -45.0, -40.5, -36.0, -30.0, -25.0, -18.0, -12.0, 0.0, 12.0, 25.0, 36.0, 45.0, 54.5};
  const double ys[] = {-36.0, -24.0, -12.0, 0.0, 12.0, 24.0, 36.0};
  for (double x : xs)
    for (double y : ys) {
      FormationSample sample;
      sample.ball = Vec2(x, y);
      for (int u = 1; u <= 11; ++u) {
        const Vec2 p = spot(s, u, sample.ball);
        sample.players[static_cast<std::size_t>(u - 1)] = Vec2(round2(p.x()), round2(p.y()));
      }
      f.samples.push_back(sample);
    }
  return f;
}

}  // namespace parallax::tactics
