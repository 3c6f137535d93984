// Ball, kick, tackle and catch functions; see ball_model.h.
#include "physics/ball_model.h"

#include <algorithm>
#include <cmath>

namespace parallax::physics {

using geom::kPi;

Vec2 ball_velocity_before_noise(const ServerParams& sp, const Vec2& vel, const Vec2& accel) {
  return accelerate(vel, accel, sp.ball_accel_max, sp.ball_speed_max);
}

BallState step_ball(const ServerParams& sp, BallState b, const Vec2& accel) {
  const Vec2 v = ball_velocity_before_noise(sp, b.vel, accel);
  b.pos += v;
  b.vel = v * sp.ball_decay;
  return b;
}

Vec2 ball_pos_after(const ServerParams& sp, const BallState& b, int n) {
  if (n <= 0) return b.pos;
  const double d = sp.ball_decay;
  return b.pos + b.vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

double ball_travel_limit(const ServerParams& sp, double speed) {
  return speed / (1.0 - sp.ball_decay);
}

int ball_cycles_to_travel(const ServerParams& sp, double speed, double dist) {
  if (dist <= 0.0) return 0;
  if (speed <= 0.0 || dist >= ball_travel_limit(sp, speed)) return -1;
  // dist = speed (1 - d^n) / (1 - d)  =>  n = log(1 - dist (1-d)/speed) / log d
  const double n = std::log(1.0 - dist * (1.0 - sp.ball_decay) / speed) / std::log(sp.ball_decay);
  return static_cast<int>(std::ceil(n - 1e-9));
}

bool ball_kickable(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                   const Vec2& ball_pos) {
  return (ball_pos - p.pos).squaredNorm() <= std::pow(type.kickable_area(sp), 2);
}

namespace {
// The two penalties of Player::kick: how far off the body and how far from the body the ball is.
struct KickPenalty {
  double dir_term, dist_term;
};
KickPenalty kick_penalty(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                         const Vec2& ball_pos) {
  const Vec2 rel = ball_pos - p.pos;
  const double dir_diff = std::fabs(geom::angle_diff_deg(geom::dir_deg(rel), p.body)) * geom::kDeg2Rad;
  const double dist_ball = rel.norm() - type.player_size - sp.ball_size;
  return {dir_diff / kPi, dist_ball / type.kickable_margin};
}
}  // namespace

double kick_rate(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                 const Vec2& ball_pos) {
  if (!ball_kickable(sp, type, p, ball_pos)) return 0.0;
  const KickPenalty k = kick_penalty(sp, type, p, ball_pos);
  return type.kick_power_rate * (1.0 - 0.25 * k.dir_term - 0.25 * k.dist_term);
}

Vec2 kick_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                const BallState& b, double power, double dir) {
  const double pw = std::clamp(power, sp.minpower, sp.maxpower);
  const double d = std::clamp(dir, sp.minmoment, sp.maxmoment);
  return geom::polar(pw * kick_rate(sp, type, p, b.pos), p.body + d);
}

double kick_max_rand(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                     const BallState& b, double power) {
  const double pw = std::clamp(power, sp.minpower, sp.maxpower);
  const KickPenalty k = kick_penalty(sp, type, p, b.pos);
  const double pos_rate = 0.5 + 0.25 * (k.dir_term + k.dist_term);
  const double speed_rate = 0.5 + 0.5 * (b.vel.norm() / (sp.ball_speed_max * sp.ball_decay));
  return std::fabs(type.kick_rand * (pw / sp.maxpower) * (pos_rate + speed_rate));
}

double max_kick_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                      const Vec2& ball_pos) {
  return std::min(sp.maxpower * kick_rate(sp, type, p, ball_pos), sp.ball_accel_max);
}

double tackle_fail_probability(const ServerParams& sp, const PlayerState& p, const Vec2& ball_pos,
                               bool foul_exponent) {
  const Vec2 r = geom::rotate(ball_pos - p.pos, -p.body);
  const double depth = r.x() > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (depth <= 1e-5) return 1.0;
  const double e = foul_exponent ? sp.foul_exponent : sp.tackle_exponent;
  const double prob = std::pow(std::fabs(r.x()) / depth, e) + std::pow(std::fabs(r.y()) / sp.tackle_width, e);
  return std::min(1.0, prob);
}

Vec2 tackle_accel(const ServerParams& sp, const PlayerState& p, const BallState& b, double angle) {
  const double a = std::clamp(angle, sp.minmoment, sp.maxmoment);
  const double ball_dir = std::fabs(geom::angle_diff_deg(geom::dir_deg(b.pos - p.pos), p.body));
  const double power = sp.max_back_tackle_power +
                       (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - std::fabs(a) / 180.0);
  const double eff = power * sp.tackle_power_rate * (1.0 - 0.5 * ball_dir / 180.0);
  return geom::polar(eff, p.body + a);
}

double tackle_max_rand(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                       const BallState& b) {
  const double fail = tackle_fail_probability(sp, p, b.pos);
  const double speed_rate = 0.5 + 0.5 * (b.vel.norm() / (sp.ball_speed_max * sp.ball_decay));
  return type.kick_rand * sp.tackle_rand_factor * (0.5 + 0.5 * (1.0 - fail) + speed_rate);
}

double catchable_reach(const ServerParams& sp, const PlayerType& type) {
  const double l = sp.catchable_area_l * (1.0 + (type.catchable_area_l_stretch - 1.0));
  return std::hypot(l, sp.catchable_area_w * 0.5);
}

double catch_probability(const ServerParams& sp, const PlayerType& type, const PlayerState& p,
                         const Vec2& ball_pos, double dir) {
  const double d = std::clamp(dir, sp.min_catch_angle, sp.max_catch_angle);
  const Vec2 r = geom::rotate(ball_pos - p.pos, -(p.body + d));
  const double stretch = type.catchable_area_l_stretch - 1.0;
  const double l_max = sp.catchable_area_l * (1.0 + stretch);
  const double l_min = sp.catchable_area_l * (1.0 - stretch);
  const double half_w = sp.catchable_area_w * 0.5;
  if (r.x() < 0.0 || r.x() > l_max || std::fabs(r.y()) > half_w) return 0.0;
  if (r.x() <= l_min || l_max - l_min < 1e-9) return sp.catch_probability;
  return sp.catch_probability * (1.0 - (r.x() - l_min) / (l_max - l_min));
}

}  // namespace parallax::physics
