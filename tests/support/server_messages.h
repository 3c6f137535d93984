// Hand-made server messages for tests: a see of the flags (and a ball) from a known pose, printed
// as the server would, and a plain sense_body.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "geom/angle.h"
#include "geom/vec2.h"
#include "rcss/commands.h"
#include "rcss/landmarks.h"
#include "rcss/parser.h"
#include "world/vision_band.h"

namespace parallax::test {

// True when `cmds` hold a command of kind `k`.
inline bool has(const std::vector<rcss::Command>& cmds, rcss::CommandKind k) {
  for (const auto& c : cmds)
    if (c.kind == k) return true;
  return false;
}

inline rcss::Message parse(const std::string& s) {
  auto r = rcss::parse_message(s);
  EXPECT_TRUE(r.message.has_value()) << s << ": " << r.warning;
  return *r.message;
}

// The right goal line straight ahead (facing +x from inside the pitch), as a see prints it: lines
// keep the quantisation in every mode and ignore the focus point.
inline std::string goal_line_r(const geom::Vec2& me, double head) {
  const double to_line = (52.5 - me.x()) / std::cos(head * geom::kDeg2Rad);
  const double dist_line = world::printed_distance(to_line, to_line, 0.01);
  const double ldir = std::rint(head > 0 ? -90 + head : 90 + head);
  char buf[64];
  std::snprintf(buf, sizeof buf, " ((l r) %.1f %.0f)", dist_line, -ldir);
  return buf;
}

// A see from (x, y) facing `head` degrees (server frame, left side), printed as the server would,
// for the flags and one ball at `ball`; `focus` (server frame) is the v18 focus point, none for
// the default at the observer.
inline std::string make_see(int t, const geom::Vec2& me, double head, const geom::Vec2& ball,
                            const geom::Vec2* focus = nullptr, bool with_ball = true) {
  std::string s = "(see " + std::to_string(t);
  auto rel = [&](const geom::Vec2& p, double q, double& d, double& dir) {
    const geom::Vec2 r = p - me;
    const double td = r.norm();
    d = world::printed_distance(td, focus ? (p - *focus).norm() : td, q);
    dir = std::rint(geom::normalize_deg(geom::dir_deg(r) - head));
  };
  for (int i = 0; i < rcss::landmark_count(); ++i) {
    const auto& lm = rcss::landmark(i);
    double d, dir;
    rel(lm.pos, 0.01, d, dir);
    if (std::fabs(dir) > 30) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, " ((%s) %.1f %.0f)", lm.name.c_str(), d, dir);
    s += buf;
  }
  double d, dir;
  rel(ball, 0.1, d, dir);
  char buf[64];
  std::snprintf(buf, sizeof buf, " ((b) %.1f %.0f)", d, dir);
  if (with_ball) s += buf;
  return s + goal_line_r(me, head) + ")";
}

// rcssserver's gaussian_see distance (visualsenderplayer.cpp, GaussianObservation::calcDistImpl):
// max(0, N(d, d * rate + fd * focus_rate)), with the generator `rng`.
inline double gaussian_distance(double d, double fd, double rate, double focus_rate, std::mt19937& rng) {
  const double sd = d * rate + fd * focus_rate;
  if (!(sd > 0)) return std::max(0.0, d);
  return std::max(0.0, std::normal_distribution<double>(d, sd)(rng));
}

// The rates of a default player type (rcssserver serverparam.cpp DIST_NOISE_RATE and friends).
struct GaussianRates {
  double rate = 0.0125, focus_rate = 0.0125;            // ball and players
  double land_rate = 0.00125, land_focus_rate = 0.00125;  // flags and goals
};

// make_see with gaussian_see distances: every flag within 30 degrees and the ball, their
// distances drawn from the server's model and printed unrounded (6 significant digits, as the
// server's stream prints them), directions rounded; the focus point at the observer (fd = d).
// The observer stands still; the ball moves with `ball_vel` and, closer than ball_vel_far_length
// (20 m, where the server always prints it), shows dist_chg and dir_chg as
// GaussianObservation::calcVel prints them. The line keeps the quantisation (lines ignore
// gaussian_see).
inline std::string make_gaussian_see(int t, const geom::Vec2& me, double head, const geom::Vec2& ball,
                                     std::mt19937& rng, const GaussianRates& r = {},
                                     const geom::Vec2& ball_vel = geom::Vec2(0, 0)) {
  std::string s = "(see " + std::to_string(t);
  char buf[160];
  auto dir_of = [&](const geom::Vec2& p) { return std::rint(geom::normalize_deg(geom::dir_deg(p - me) - head)); };
  for (int i = 0; i < rcss::landmark_count(); ++i) {
    const auto& lm = rcss::landmark(i);
    const double dir = dir_of(lm.pos);
    if (std::fabs(dir) > 30) continue;
    const double d = (lm.pos - me).norm();
    std::snprintf(buf, sizeof buf, " ((%s) %g %.0f)", lm.name.c_str(),
                  gaussian_distance(d, d, r.land_rate, r.land_focus_rate, rng), dir);
    s += buf;
  }
  const double bd = (ball - me).norm();
  const double printed = gaussian_distance(bd, bd, r.rate, r.focus_rate, rng);
  if (bd < 20.0 && bd > 0) {
    const geom::Vec2 e = (ball - me) / bd;
    const double raw = ball_vel.dot(e);
    const double dc = (ball_vel.y() * e.x() - ball_vel.x() * e.y()) / bd * geom::kRad2Deg;
    const double dir_chg = dc == 0.0 ? 0.0 : world::quantize(dc, 0.1);
    const double dist_chg = world::quantize(raw * (printed / bd), 0.01);
    std::snprintf(buf, sizeof buf, " ((b) %g %.0f %g %g)", printed, dir_of(ball), dist_chg, dir_chg);
  } else {
    std::snprintf(buf, sizeof buf, " ((b) %g %.0f)", printed, dir_of(ball));
  }
  s += buf;
  return s + goal_line_r(me, head) + ")";
}

// `see` with players added as the server prints near ones: ((p "team" unum) dist dir).
struct SeenPlayer {
  std::string team;
  int unum = 0;
  geom::Vec2 pos;
};
inline std::string add_players(std::string see, const geom::Vec2& me, double head, const std::vector<SeenPlayer>& players) {
  std::string add;
  for (const auto& p : players) {
    const geom::Vec2 r = p.pos - me;
    const double d = world::printed_distance(r.norm(), r.norm(), 0.1);
    const double dir = std::rint(geom::normalize_deg(geom::dir_deg(r) - head));
    char buf[96];
    std::snprintf(buf, sizeof buf, " ((p \"%s\" %d) %.1f %.0f)", p.team.c_str(), p.unum, d, dir);
    add += buf;
  }
  see.insert(see.size() - 1, add);
  return see;
}

inline constexpr const char* kSb =
    "(sense_body %d (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
    "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
    "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
    "(focus_point 0 0))";

inline std::string sb(int t) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kSb, t);
  return buf;
}

// The same with one of its parts (`from`, as kSb prints it) replaced by `to`.
inline std::string sb_with(int t, const std::string& from, const std::string& to) {
  std::string s = sb(t);
  return s.replace(s.find(from), from.size(), to);
}

// The same with the kick counter at `kicks` (the server counts the kicks it carried out).
inline std::string sb_kicks(int t, int kicks) { return sb_with(t, "(kick 0)", "(kick " + std::to_string(kicks) + ")"); }

// The same with the focus point at `dist` and `dir` (degrees, relative to the neck).
inline std::string sb_focus(int t, double dist, double dir) {
  std::string s = sb(t);
  char tail[64];
  std::snprintf(tail, sizeof tail, "(focus_point %g %g))", dist, dir);
  return s.substr(0, s.rfind("(focus_point")) + tail;
}

}  // namespace parallax::test
