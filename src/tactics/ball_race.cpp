// The ball race; see ball_race.h.
#include "tactics/ball_race.h"

#include <algorithm>
#include <cmath>

#include "geom/angle.h"
#include "tactics/goalie_geometry.h"

namespace parallax::tactics {

RunProfile::RunProfile(const rcss::ServerParams& sp, const rcss::PlayerType& type) {
  speed_max_ = type.real_speed_max(sp);
  const double accel = sp.max_dash_power * type.dash_power_rate * type.effort_max;
  dist_.assign(kMaxCycles + 1, 0.0);
  double v = 0.0, p = 0.0;
  for (int k = 1; k <= kMaxCycles; ++k) {
    v = std::min(v + accel, type.player_speed_max);  // the server's _inc caps the speed
    p += v;
    v *= type.player_decay;
    dist_[static_cast<std::size_t>(k)] = p;
    // The decayed velocity is what the next dash builds on: v is the post-decay speed here.
  }
}

double RunProfile::dist(int cycles) const {
  if (cycles <= 0 || dist_.empty()) return 0.0;
  if (cycles <= kMaxCycles) return dist_[static_cast<std::size_t>(cycles)];
  return dist_.back() + (cycles - kMaxCycles) * speed_max_;
}

bool can_reach(const RacePlayer& p, const Vec2& b, int t, double extra) {
  // His velocity carries him on meanwhile (it decays geometrically).
  const double q = p.decay;
  return can_reach_from(p, p.pos + p.vel * ((1.0 - std::pow(q, t)) / (1.0 - q)), b, t, extra);
}

bool can_reach_from(const RacePlayer& p, const Vec2& from, const Vec2& b, int t, double extra) {
  const Vec2 to = b - from;
  const double len = to.norm();
  const double d = len - p.control - extra;
  if (d <= 0.0) return true;
  int turns = 0;
  if (p.body) {
    const double off = std::fabs(geom::angle_diff_deg(geom::dir_deg(to), *p.body));
    // Dashing slightly off still passes within his control radius of the ball.
    const double tol = std::max(12.0, geom::kRad2Deg * std::atan2(p.control, std::max(len, 0.1)));
    const double one_turn = 180.0 / (1.0 + p.inertia * p.vel.norm());
    if (off > tol && d > 0.6) turns = off <= one_turn ? 1 : 2;
  } else if (p.teammate && d > 0.6) {
    turns = 1;  // a teammate's body we do not know: count the turn (our side errs safe)
  }
  if (t <= turns) return false;
  return p.run->dist(t - turns) >= d;
}

namespace {
constexpr double kHalfLength = 52.5, kHalfWidth = 34.0;  // the pitch's fixed size

// The server's ball out of play: beyond a line by more than its radius.
bool off_pitch(const Vec2& b, double ball_size) {
  return std::fabs(b.x()) > kHalfLength + ball_size || std::fabs(b.y()) > kHalfWidth + ball_size;
}
}  // namespace

RaceResult race(const RaceField& field, const Vec2& ball_pos, const Vec2& ball_vel, const RaceOptions& opt) {
  const auto& sp = *field.sp;
  RaceResult r;
  const double q = sp.ball_decay;
  Vec2 b = ball_pos, v = ball_vel;
  double spread_sum = 0.0;  // sum of q^k: the path's noise grows with it
  const int n = static_cast<int>(field.players.size());
  // Each player's drift: his velocity carries him sum_{k<t} q^k times itself.
  std::vector<double> qpow(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) qpow[static_cast<std::size_t>(i)] = std::pow(field.players[static_cast<std::size_t>(i)].decay, opt.delay);
  for (int step = 0; step <= opt.horizon; ++step) {
    const int t = step + opt.delay;  // cycles everybody has had to move
    if (step > 0) {
      const Vec2 prev = b;
      b += v;
      v *= q;
      spread_sum = spread_sum * q + 1.0;
      if (off_pitch(b, sp.ball_size)) {
        r.out_cycle = t;
        r.out_ball = b;
        if (b.x() > kHalfLength && prev.x() <= kHalfLength + sp.ball_size) {
          const double a = (kHalfLength - prev.x()) / std::max(1e-9, b.x() - prev.x());
          const double y = prev.y() + a * (b.y() - prev.y());
          if (std::fabs(y) < sp.goal_width * 0.5) {
            r.goal_cycle = t;
            r.goal_y = y;
          }
        }
        break;
      }
    }
    r.last_ball = b;
    const bool closed = opt.our_area_closed && ball_in_our_penalty_area(sp, b);
    const double spread = field.ball_error + field.kick_noise * spread_sum;
    for (int i = 0; i < n; ++i) {
      if (i == opt.skip) continue;
      const RacePlayer& p = field.players[static_cast<std::size_t>(i)];
      const double qp = qpow[static_cast<std::size_t>(i)];
      qpow[static_cast<std::size_t>(i)] = qp * p.decay;
      const Vec2 from = p.pos + p.vel * ((1.0 - qp) / (1.0 - p.decay));
      if (closed) continue;
      if (p.teammate) {
        if (!opt.mates || r.mate >= 0 || p.offside || step < opt.mate_min_step) continue;
        if (can_reach_from(p, from, b, t - opt.mate_reaction, -p.uncertainty)) {
          r.mate = i;
          r.mate_cycle = t;
          r.mate_ball = b;
        }
      } else {
        if (r.opp >= 0 || (t == 0 && opt.contest_now)) continue;
        // Before anybody has moved (a kick this cycle) only an opponent who has the ball in his
        // control now plays it: it is gone before he can step to it, and the region of where he
        // may be grows only as he moves. Counted with that region, a HELIOS player 1.1-2 m off
        // had "won" every kick of ours at the ball, the hold beat them by a fraction, and such
        // holds in our third were lost 76 % of the time (s18g: 3.4 goals a match followed),
        // while passes chosen at chances under 0.5 arrived 69 % of the time.
        const double reach_extra = t == 0 ? 0.0 : p.uncertainty + spread;
        if (can_reach_from(p, from, b, t, reach_extra)) {
          r.opp = i;
          r.opp_cycle = t;
          r.opp_ball = b;
        }
      }
    }
    if (r.opp >= 0 && (r.mate >= 0 || !opt.mates)) break;
    const int first = r.mate >= 0 ? (r.opp >= 0 ? std::min(r.mate_cycle, r.opp_cycle) : r.mate_cycle) : r.opp_cycle;
    if (first >= 0 && t >= first + opt.follow) break;
  }
  return r;
}

bool opponent_controls(const RaceField& field, const Vec2& ball) {
  for (const RacePlayer& p : field.players)
    if (!p.teammate && can_reach_from(p, p.pos, ball, 0, 0.0)) return true;  // as the race's first step
  return false;
}

int cycles_to_leave(const rcss::ServerParams& sp, const Vec2& pos, const Vec2& vel, int max_cycles) {
  // The path lies on the segment from `pos` to where the ball would stop: with both ends inside
  // the (convex) pitch it never leaves, and most kicks need no stepping.
  if (!off_pitch(pos, sp.ball_size) && !off_pitch(pos + vel / (1.0 - sp.ball_decay), sp.ball_size)) return -1;
  Vec2 b = pos, v = vel;
  for (int t = 1; t <= max_cycles && v.squaredNorm() > 1e-4; ++t) {
    b += v;
    v *= sp.ball_decay;
    if (off_pitch(b, sp.ball_size)) return t;
  }
  return -1;
}

double margin_probability(double margin) { return 1.0 / (1.0 + std::exp(-1.6 * (margin - 0.5))); }

double one_kick_speed(const rcss::ServerParams& sp, const Vec2& ball_vel, double accel_max, double dir) {
  // The largest s with |s u - v| <= accel_max, u the unit vector of dir.
  const Vec2 u = geom::polar(1.0, dir);
  const double along = ball_vel.dot(u);
  const double disc = accel_max * accel_max - ball_vel.squaredNorm() + along * along;
  if (disc < 0.0) return 0.0;
  return std::clamp(along + std::sqrt(disc), 0.0, sp.ball_speed_max);
}

}  // namespace parallax::tactics
