// Goalie geometry; see goalie_geometry.h.
#include "tactics/goalie_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "physics/ball_model.h"
#include "physics/player_model.h"

namespace parallax::tactics {

bool just_kicked_by(const Vec2& player, const Vec2& ball, const Vec2& ball_vel) {
  constexpr double kKickerRadius = 2.5, kKickerBallSpeed = 0.8;
  const Vec2 away = ball - player;
  return away.norm() < kKickerRadius && ball_vel.norm() > kKickerBallSpeed && ball_vel.dot(away) > 0.0;
}

using geom::kDeg2Rad;
using geom::kRad2Deg;
using physics::PlayerCommand;
using physics::PlayerState;
using physics::ReachMode;

bool in_our_goal_area(const Vec2& p, double margin) {
  return p.x() < kGoalAreaX + margin && std::fabs(p.y()) < kGoalAreaHalfWidth + margin;
}

Vec2 clamp_to_pitch(const Vec2& p) {
  return Vec2(std::clamp(p.x(), kGoalLineX, -kGoalLineX), std::clamp(p.y(), -34.0, 34.0));
}

Vec2 keep_out_of_goal_area(const Vec2& p, const Vec2& from, double margin) {
  if (!in_our_goal_area(p, margin)) return p;
  const double front = kGoalAreaX + margin;
  const double side = kGoalAreaHalfWidth + margin;
  if (in_our_goal_area(from, margin)) {
    // Both inside: the nearest point of the front or side edge (the front on a tie).
    const double to_front = front - p.x();
    const double to_side = side - std::fabs(p.y());
    if (to_front <= to_side) return Vec2(front, p.y());
    return Vec2(p.x(), p.y() >= 0.0 ? side : -side);
  }
  // Where the segment from -> p enters the area: the latest entry over the three half-planes
  // (x < front, y < side, y > -side), each of which the segment enters at most once.
  const Vec2 d = p - from;
  double s = 0.0;
  int binding = 0;  // 0 front, 1 upper side, 2 lower side
  if (from.x() >= front && d.x() != 0.0) {
    s = (front - from.x()) / d.x();
  }
  if (from.y() >= side && d.y() != 0.0) {
    const double sy = (side - from.y()) / d.y();
    if (sy > s) {
      s = sy;
      binding = 1;
    }
  } else if (from.y() <= -side && d.y() != 0.0) {
    const double sy = (-side - from.y()) / d.y();
    if (sy > s) {
      s = sy;
      binding = 2;
    }
  }
  Vec2 q = from + d * std::clamp(s, 0.0, 1.0);
  // Snap onto the boundary so rounding cannot leave it a hair inside.
  if (binding == 0) q.x() = front;
  if (binding == 1) q.y() = side;
  if (binding == 2) q.y() = -side;
  return q;
}

bool ball_in_our_penalty_area(const rcss::ServerParams& sp, const Vec2& ball, double margin) {
  const double bs = sp.ball_size;
  return ball.x() >= kGoalLineX - bs && ball.x() <= kPenaltyAreaX + bs - margin &&
         std::fabs(ball.y()) <= kPenaltyAreaHalfWidth + bs - margin;
}

Vec2 posts_bisector_point(const Vec2& ball) {
  const Vec2 lower(kGoalLineX, -kGoalHalfWidth), upper(kGoalLineX, kGoalHalfWidth);
  const double a = geom::dist(ball, lower), b = geom::dist(ball, upper);
  if (a + b < 1e-12) return Vec2(kGoalLineX, 0.0);
  return lower + (upper - lower) * (a / (a + b));
}

Vec2 goalie_guard_point(const Vec2& ball, const GuardOptions& opt) {
  const Vec2 g = posts_bisector_point(ball);
  const double dist = geom::dist(ball, g);
  if (dist < 1e-6) return Vec2(opt.min_x, std::clamp(ball.y(), -kGoalHalfWidth, kGoalHalfWidth));
  const Vec2 u = (ball - g) / dist;
  const double cos_phi = std::max(0.0, u.x());
  const double depth = std::min({opt.max_depth, opt.max_fraction * dist,
                                 opt.depth_base + opt.depth_rate * dist}) *
                       (0.4 + 0.6 * cos_phi);
  Vec2 p = g + u * depth;
  if (p.x() < opt.min_x) {
    const double slid = u.x() > 1e-6 ? (opt.min_x - g.x()) / u.x() : 1e18;
    if (slid - depth <= 1.0 && slid <= dist) {
      p = g + u * slid;
      p.x() = std::max(p.x(), opt.min_x);  // rounding
    } else {
      p.x() = opt.min_x;
    }
  }
  return p;
}

GoalieReachTable::GoalieReachTable(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                                   double reach)
    : type_id_(type.id),
      cells_(static_cast<std::size_t>(kSide) * kSide, static_cast<unsigned short>(kUnreachable * 100)) {
  // For each dash direction, where n full dashes from rest take him (P_n); a cell within `reach`
  // of P_n but not of P_(n-1) is reached part way through the n-th cycle, interpolated on the
  // distances. The fewest cycles over the directions, in hundredths.
  constexpr int kMaxCycles = 30;
  const int r_cells = static_cast<int>(std::ceil(reach / kStep)) + 1;
  // The catch direction is within min/max_catch_angle (+-90) of the body, and the catch area
  // is catchable_area_w wide: behind his body line he catches only within half that width of it
  // (less the margin `reach` leaves against the catch radius). A ball passing behind his back
  // farther off is his by a kick only.
  const double back = std::max(0.0, std::min(reach, 0.5 * sp.catchable_area_w - (catch_radius(sp, type, 1.0) - reach)));
  const bool all_round = sp.max_catch_angle >= 180.0 && sp.min_catch_angle <= -180.0;
  for (int dir = -180; dir < 180; dir += 5) {
    PlayerState s;
    s.body = 0.0;
    PlayerCommand dash;
    dash.action = physics::BodyAction::kDash;
    dash.power = 100.0;
    dash.dir = dir;
    Vec2 prev = s.pos;
    for (int n = 0; n <= kMaxCycles; ++n) {
      if (n > 0) {
        prev = s.pos;
        s = physics::step_player(sp, type, s, dash);
        s.stamina = sp.stamina_max;  // the table is about speed; stamina is the caller's policy
      }
      const long cx = std::lround(s.pos.x() / kStep), cy = std::lround(s.pos.y() / kStep);
      for (long ix = cx - r_cells; ix <= cx + r_cells; ++ix) {
        for (long iy = cy - r_cells; iy <= cy + r_cells; ++iy) {
          if (!in_table(ix, iy)) continue;
          const Vec2 cell(ix * kStep, iy * kStep);
          const double d_now = geom::dist(cell, s.pos);
          if (d_now > reach || (!all_round && cell.x() - s.pos.x() < -back)) continue;
          double t = n;
          const double d_before = geom::dist(cell, prev);
          if (n > 0 && d_before > reach) t = n - 1 + (d_before - reach) / (d_before - d_now);
          auto& c = cells_[index(ix, iy)];
          c = std::min(c, static_cast<unsigned short>(std::lround(t * 100.0)));
        }
      }
    }
  }
}

double GoalieReachTable::cycles(const Vec2& offset_body) const {
  if (cells_.empty()) return kUnreachable;
  const long ix = std::lround(offset_body.x() / kStep), iy = std::lround(offset_body.y() / kStep);
  if (!in_table(ix, iy)) return kUnreachable;
  return cells_[index(ix, iy)] * 0.01;
}

ShotAims::ShotAims(const Vec2& ball, const MinimaxGuardOptions& opt) {
  const int n_aims = std::max(2, opt.targets);
  paths_.resize(static_cast<std::size_t>(n_aims));
  for (int i = 0; i < n_aims; ++i) {
    const double ty = -kGoalHalfWidth + 0.3 + (2.0 * kGoalHalfWidth - 0.6) * i / (n_aims - 1);
    const Vec2 to(kGoalLineX, ty);
    if (geom::dist(to, ball) < 1e-6) continue;
    const Vec2 dir = (to - ball).normalized();
    Vec2 p = ball;
    double v = opt.shot_speed;
    auto& path = paths_[static_cast<std::size_t>(i)];
    for (int k = 1; k <= 40 && v > 0.05; ++k) {
      p += dir * v;
      v *= opt.decay;
      if (p.x() < kGoalLineX) break;
      path.push_back(p);
    }
  }
}

ShotAims::Margins ShotAims::margins(const Vec2& at, double body, const GoalieReachTable& table,
                                    double give_up_below) const {
  const double c = std::cos(body * kDeg2Rad), s = std::sin(body * kDeg2Rad);
  Margins out;
  out.worst = GoalieReachTable::kUnreachable;
  double sum = 0.0;
  for (const auto& path : paths_) {
    double m = -GoalieReachTable::kUnreachable;
    for (std::size_t k = 0; k < path.size(); ++k) {  // k dashes when the ball is at point k + 1
      const Vec2 d = path[k] - at;
      m = std::max(m, static_cast<double>(k) - table.cycles(Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y())));
    }
    out.worst = std::min(out.worst, m);
    if (out.worst < give_up_below) return out;
    sum += m;
  }
  out.mean = paths_.empty() ? 0.0 : sum / static_cast<double>(paths_.size());
  return out;
}

namespace {
constexpr double kWideBandAngle = 60.0;     // degrees off the goal's axis
constexpr double kWideBandDistance = 20.0;  // metres from the goal's centre
// The wide band's depths: in front of the line, where a pull-back crosses the goal area.
constexpr double kWideBandMinX = kGoalLineX + 2.0, kWideBandMaxX = kGoalLineX + 2.7;
}  // namespace

MinimaxGuardOptions guard_band(const Vec2& ball) {
  MinimaxGuardOptions opt;
  const Vec2 rel = ball - Vec2(kGoalLineX, 0.0);
  const double off_axis = kRad2Deg * std::atan2(std::fabs(rel.y()), std::max(rel.x(), 0.0));
  if (rel.norm() < kWideBandDistance && off_axis >= kWideBandAngle) {
    opt.min_x = kWideBandMinX;
    opt.max_x = kWideBandMaxX;
  }
  return opt;
}

GuardSpot minimax_guard(const Vec2& ball, double body, const GoalieReachTable& table,
                        const MinimaxGuardOptions& opt) {
  const ShotAims aims(ball, opt);
  const double bisector_y = posts_bisector_point(ball).y();
  GuardSpot best;
  best.body = body;
  best.pos = goalie_guard_point(ball);
  // The whole band at 0.25 m across (a coarse search and a fine one around its best missed
  // better spots: the margins change by tenths of a cycle from one quarter-metre to the next).
  const double max_x = std::min(opt.max_x, ball.x() - 1.5);
  for (double x = opt.min_x; x <= max_x + 1e-9; x += 0.5) {
    for (double y = -7.0; y <= 7.0 + 1e-9; y += 0.25) {
      const auto m = aims.margins(Vec2(x, y), body, table, best.margin - 0.1);
      if (m.worst < best.margin - 0.1) continue;  // cannot win
      const double score = m.worst + 0.03 * std::min(m.mean, m.worst + 3.0) -
                           0.01 * std::fabs(y - bisector_y) - 0.001 * (x - opt.min_x);
      if (score > best.score) {
        best.margin = m.worst;
        best.score = score;
        best.pos = Vec2(x, y);
      }
    }
  }
  return best;
}

Vec2 blocking_point(const Vec2& holder, const Vec2& goal, double distance) {
  const Vec2 d = goal - holder;
  const double len = d.norm();
  if (len < 1e-9) return keep_out_of_goal_area(holder, holder);
  const Vec2 p = holder + d * (std::clamp(distance, 0.0, len) / len);
  return keep_out_of_goal_area(p, holder);
}

std::optional<ShotOnGoal> predict_shot(const rcss::ServerParams& sp, const Vec2& pos,
                                       const Vec2& vel, int max_cycles) {
  const double over = kGoalLineX - sp.ball_size;  // the server's "over the line"
  if (vel.x() >= 0.0 || pos.x() < over || max_cycles <= 0) return std::nullopt;
  ShotOnGoal shot;
  shot.path.push_back(pos);
  physics::BallState b{pos, vel};
  for (int k = 1; k <= max_cycles; ++k) {
    const Vec2 prev = b.pos;
    b = physics::step_ball(sp, b);
    shot.path.push_back(b.pos);
    if (b.pos.x() < over) {
      const Vec2 step = b.pos - prev;  // step.x() < 0 here
      const auto y_at = [&](double x) { return prev.y() + (x - prev.x()) / step.x() * step.y(); };
      if (std::fabs(y_at(over)) > kGoalHalfWidth + sp.ball_size) return std::nullopt;
      shot.cycle = k;
      shot.point = Vec2(kGoalLineX, y_at(kGoalLineX));
      return shot;
    }
    if (std::fabs(b.pos.y()) > 34.0 + sp.ball_size) return std::nullopt;  // out over the touch line
    if (b.vel.norm() < 1e-3) return std::nullopt;  // stops short
  }
  return std::nullopt;
}

namespace {

// The goalie after following `mode` towards `target` for `n` cycles, and the plan's first command.
struct Simulated {
  PlayerState state;
  PlayerCommand first;
};

Simulated follow(const rcss::ServerParams& sp, const rcss::PlayerType& type, const PlayerState& s0,
                 const Vec2& target, ReachMode mode, double tolerance, double max_power, int n) {
  physics::ReachOptions ro;
  ro.tolerance = tolerance;
  ro.max_power = max_power;
  Simulated out{s0, PlayerCommand{}};
  for (int k = 1; k <= n; ++k) {
    const PlayerCommand c = physics::reach_command(sp, type, out.state, target, mode, ro);
    if (k == 1) out.first = c;
    out.state = physics::step_player(sp, type, out.state, c);
  }
  return out;
}

// Moves that need no turn first: a shot changes its estimated path from cycle to cycle, and a
// plan that starts with a turn is re-made before it dashes. Turning is the last resort.
constexpr std::array<ReachMode, 3> kModes = {ReachMode::kOmniDash, ReachMode::kAuto,
                                             ReachMode::kTurnThenDash};

}  // namespace

std::optional<GoalieSave> plan_save(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                                    const PlayerState& goalie, const ShotOnGoal& shot,
                                    const SaveOptions& opt) {
  const double catch_r =
      opt.may_catch ? catch_radius(sp, type, opt.min_catch_probability) - opt.catch_margin : 0.0;
  const double kick_r = type.kickable_area(sp) - opt.kick_margin;
  const int last = std::min(shot.cycle - 1, static_cast<int>(shot.path.size()) - 1);
  const double reach_r = std::max(catch_r, kick_r);
  // Of the cycles he can make, the one nearest to where he stands: the least movement leaves the
  // most room for error in the ball's estimated path (running at the ball's early positions means
  // turning towards it and being wrong-footed when the estimate moves). A catch beats a kick-away.
  std::optional<GoalieSave> best;
  double best_move = 1e18;
  for (int t = 0; t <= last; ++t) {
    const Vec2 target = shot.path[static_cast<std::size_t>(t)];
    const double move = geom::dist(goalie.pos, target);
    // Nobody covers more than player_speed_max per cycle.
    if (move - reach_r > t * type.player_speed_max + 1e-6) continue;
    std::optional<GoalieSave> here;
    const bool catchable = catch_r > 0.0 && ball_in_our_penalty_area(sp, target, opt.area_margin);
    if (catchable) {
      for (ReachMode mode : kModes) {
        const Simulated sim = follow(sp, type, goalie, target, mode, catch_r, opt.max_power, t);
        if (geom::dist(sim.state.pos, target) > catch_r) continue;
        const double p = catch_probability(sp, type, sim.state.pos, sim.state.body, target);
        if (p < opt.min_catch_probability) continue;
        here = GoalieSave{t, target, true, p, mode, sim.first};
        break;
      }
    }
    if (!here) {
      for (ReachMode mode : kModes) {
        const Simulated sim = follow(sp, type, goalie, target, mode, kick_r, opt.max_power, t);
        if (geom::dist(sim.state.pos, target) <= kick_r) {
          here = GoalieSave{t, target, false, 0.0, mode, sim.first};
          break;
        }
      }
    }
    if (!here) continue;
    const bool better = !best || (here->catch_ball && !best->catch_ball) ||
                        (here->catch_ball == best->catch_ball && move < best_move);
    if (better) {
      best = here;
      best_move = move;
    }
  }
  return best;
}

bool catch_allowed(const rcss::ServerParams& sp, const CatchSituation& s, double margin) {
  if (!s.play_on) return false;
  if (s.cycles_since_catch < sp.catch_ban_cycle) return false;
  if (!ball_in_our_penalty_area(sp, s.ball, margin)) return false;
  if (sp.back_passes) {
    if (s.last_kicker == Kicker::kTeammate) return false;
    if (s.last_kicker == Kicker::kSelf && s.kicker_before_last != Kicker::kOpponent) return false;
  }
  return true;
}

namespace {

struct CatchArea {
  double l_min, l_max, half_w;
};

CatchArea catch_area(const rcss::ServerParams& sp, const rcss::PlayerType& type) {
  const double delta = sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
  return {sp.catchable_area_l - delta, sp.catchable_area_l + delta, sp.catchable_area_w * 0.5};
}

// The probability for a ball at `x` along the catch direction (inside the width).
double probability_at(const rcss::ServerParams& sp, const CatchArea& a, double x) {
  if (x < 0.0 || x > a.l_max) return 0.0;
  if (x <= a.l_min) return sp.catch_probability;
  const double p = sp.catch_probability * (1.0 - (x - a.l_min) / (a.l_max - a.l_min));
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace

CatchChance best_catch(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                       const Vec2& goalie_pos, double body_deg, const Vec2& ball) {
  const CatchArea area = catch_area(sp, type);
  const Vec2 rel = ball - goalie_pos;
  const double d = rel.norm();
  if (d < 1e-9) return {probability_at(sp, area, 0.0), 0.0};
  // e = (ball direction) - (body + dir) is the ball's angle off the catch direction; the ball is
  // inside the width when d |sin e| <= w/2 (and in front when |e| <= 90), and x = d cos e along
  // it. The probability is highest once x <= l_min, so aim as straight at the ball as that allows
  // (|e| = acos(l_min / d), 0 when the ball is within l_min): our estimate of the ball and of our
  // body has errors, and a ball aimed at the edge of the width is lost by a few centimetres.
  const double a = geom::angle_diff_deg(geom::dir_deg(rel), body_deg);
  const double e_lim =
      (area.half_w >= d ? 90.0 : std::asin(area.half_w / d) * kRad2Deg) * (1.0 - 1e-9);
  const double e_need = d <= area.l_min ? 0.0 : std::acos(area.l_min / d) * kRad2Deg;
  CatchChance best;
  double best_x = 1e18, best_e = 1e18;
  for (double wrap : {-360.0, 0.0, 360.0}) {
    const double lo = std::max(a - sp.max_catch_angle + wrap, -e_lim);
    const double hi = std::min(a - sp.min_catch_angle + wrap, e_lim);
    if (lo > hi) continue;
    for (double want : {e_need, -e_need}) {
      const double e = std::clamp(want, lo, hi);
      const double x = std::max(d * std::cos(e * kDeg2Rad), area.l_min);  // flat up to l_min
      if (x < best_x - 1e-12 || (x <= best_x + 1e-12 && std::fabs(e) < best_e)) {
        best_x = x;
        best_e = std::fabs(e);
        best.dir = geom::normalize_deg(a + wrap - e);
      }
    }
  }
  if (best_x > 1e17) return {};
  best.probability = probability_at(sp, area, best_x);
  if (best.probability <= 0.0) best.dir = 0.0;
  return best;
}

double catch_probability(const rcss::ServerParams& sp, const rcss::PlayerType& type,
                         const Vec2& goalie_pos, double body_deg, const Vec2& ball) {
  return best_catch(sp, type, goalie_pos, body_deg, ball).probability;
}

double catch_radius(const rcss::ServerParams& sp, const rcss::PlayerType& type, double p) {
  if (p > sp.catch_probability) return 0.0;
  const CatchArea area = catch_area(sp, type);
  double x = area.l_max;
  if (area.l_max - area.l_min > 1e-9 && sp.catch_probability > 0.0)
    x = area.l_min + std::clamp(1.0 - p / sp.catch_probability, 0.0, 1.0) * (area.l_max - area.l_min);
  return std::hypot(x, area.half_w);
}

}  // namespace parallax::tactics
