// The two estimators. B0: centre of the band, replaced on every sighting, dead reckoning.
// Denoiser: a Kalman prediction with a motion prior fitted on real play, cut to the exact
// sighting region intersected with the worst-case reach region (denoising-notes.md).
#include "world/track_filter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "world/truncated_gaussian.h"

namespace parallax::world {

using geom::ConvexPolygon;
using geom::Vec2;
using Eigen::Matrix2d;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

ConvexPolygon Sighting::region() const {
  const double lo = std::max(0.0, band.lo - self_margin), hi = band.hi + self_margin;
  // The self margin also turns the sector sideways: a self error e moves the sector by e.
  const double side = hi > 0 ? std::atan2(self_margin, std::max(hi, 1.0)) * geom::kRad2Deg : 0;
  return ConvexPolygon::sector(origin, lo, hi, dir - dir_halfwidth - side, dir + dir_halfwidth + side);
}

LogLikelihood Sighting::log_likelihood() const {
  if (!gauss) return {};
  return [g = *gauss, o = origin](const Vec2& p) { return g.log_likelihood(p - o); };
}

namespace {

// The velocity after a known push (our own kick): accel added, the speed capped as the server's
// ball does.
Vec2 pushed_velocity(const Vec2& v, const Motion& m) {
  if (!m.accel) return v;
  Vec2 out = v + *m.accel;
  const double n = out.norm();
  if (n > m.speed_max) out *= m.speed_max / n;
  return out;
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// ----------------------------------------------------------------------------- B0
class BaselineFilter final : public TrackFilter {
 public:
  BaselineFilter(const Sighting& s) { observe(s, Motion{}); }
  std::unique_ptr<TrackFilter> clone() const override { return std::make_unique<BaselineFilter>(*this); }

  void predict(const Motion& m) override {
    ++since_seen_;
    if (m.frozen) return;
    vel_ = pushed_velocity(vel_, m);
    if (m.collided) {
      pos_ += 0.5 * vel_;
      vel_ *= -0.1;
    } else {
      pos_ += vel_;
    }
    vel_ *= m.decay;
  }
  void observe(const Sighting& s, const Motion& m) override {
    const Vec2 p = s.centre();
    if (!finite(p)) return;
    if (s.vel) {
      vel_ = *s.vel;
    } else if (seen_ && since_seen_ >= 1 && since_seen_ <= 3) {
      // Difference of the last two sightings, as a post-decay velocity.
      vel_ = (p - last_seen_) / since_seen_ * m.decay;
    }
    pos_ = last_seen_ = p;
    seen_ = true;
    since_seen_ = 0;
    region_ = s.region();
  }
  void hear(const Vec2& pos, double, const std::optional<Vec2>& vel, bool) override {
    if (!finite(pos)) return;
    pos_ = pos;
    if (vel && finite(*vel)) vel_ = *vel;
  }
  void relocate(const Vec2& pos, double) override {
    if (finite(pos)) pos_ = pos;
  }
  void place(const Vec2& pos, double sigma) override {
    if (!finite(pos)) return;
    pos_ = last_seen_ = pos;
    vel_ = Vec2(0, 0);
    since_seen_ = 0;
    region_ = ConvexPolygon::circle(pos, 2.0 * sigma + 0.01, 8);
  }
  Vec2 pos() const override { return pos_; }
  Vec2 vel() const override { return vel_; }
  double vel_sigma() const override { return 1.0; }  // B0 keeps no error
  double pos_sigma() const override { return 0.1 + 0.5 * since_seen_; }
  ConvexPolygon region() const override { return region_.translated(pos_ - last_seen_); }

 private:
  Vec2 pos_{0, 0}, vel_{0, 0}, last_seen_{0, 0};
  bool seen_ = false;
  int since_seen_ = 0;
  ConvexPolygon region_;
};

// ------------------------------------------------------------------------ denoiser
// Motion prior: a player's displacement is 0.942 of the last one (fitted on match-01's truth)
// plus noise 0.20 m along and 0.10 m across the motion (the truth's 0.147/0.078, widened for
// what our own estimate of the last displacement gets wrong; tuned on replays). With the body
// direction seen in the last three cycles the player is mostly dashing along it: 0.65 of the
// last displacement plus 0.17 m along the body (the truth's least squares gives 0.825/0.074 over
// all players, standing ones included; replays of seen players prefer the stronger push).
// Ball: server decay plus its movement noise.
struct Prior {
  double keep = 0.942, along = 0.20, across = 0.10, still = 0.11;
  double keep_body = 0.65, body_push = 0.17;
  double ball_kick_sigma = 0.35;  // m/cycle per axis when a player may touch the ball
};

Matrix2d axis_cov(const Vec2& dir, double s_along, double s_across) {
  const double n = dir.norm();
  if (n < 1e-9) return Matrix2d::Identity() * (0.5 * (s_along * s_along + s_across * s_across));
  const Vec2 u = dir / n, v(-u.y(), u.x());
  return s_along * s_along * u * u.transpose() + s_across * s_across * v * v.transpose();
}

// After a collision with us the ball's velocity is -0.1 of its decayed speed: its 1-sigma error
// this share of that, plus a floor for a touch by someone else in the same step.
constexpr double kCollisionVelShare = 0.3;
constexpr double kCollisionVelFloor = 0.03;
// A heard position further than this (squared Mahalanobis) from the prediction replaces it.
constexpr double kHeardGate = 16.0;
constexpr double kHeardVelSigma = 0.08;  // m/cycle: a speaker's velocity estimate and the codec

class DenoiserFilter final : public TrackFilter {
 public:
  DenoiserFilter(const Sighting& s, const Motion& m) : ball_(m.ball), decay_(m.decay) { reset(s, m); }
  std::unique_ptr<TrackFilter> clone() const override { return std::make_unique<DenoiserFilter>(*this); }

  void predict(const Motion& m) override {
    decay_ = m.decay;
    ++k_;
    collided_ = ball_ && m.collided && !m.frozen;
    if (m.frozen) return;
    Mat4 F = Mat4::Identity();
    Mat4 Q = Mat4::Zero();
    const Vec2 d = x_.tail<2>();
    Vec2 push(0, 0);  // players: the mean dash along a body seen lately
    double collided_speed = 0.0;  // the ball's speed (after any push) as it hit us
    if (ball_) {
      x_.tail<2>() = pushed_velocity(x_.tail<2>(), m);
      if (m.collided) {  // it stopped against us: about half the step, then -0.1 of the speed
        collided_speed = x_.tail<2>().norm();
        // Where it stopped depends on where we were, not on its path: the region widens as for
        // a kick. Where the prediction still has no weight at the sighting, observe() resets the
        // position but keeps this collision's velocity (collided_), not the step before it.
        kick_possible_ = true;
        x_.head<2>() += 0.5 * x_.tail<2>();
        x_.tail<2>() *= -0.1;
        P_.block<2, 2>(0, 0) += Matrix2d::Identity() * 0.09;
      }
      // p' = p + v + e, v' = decay (v + e): e is movement noise (|e| <= rand |v|) or a kick.
      F.block<2, 2>(0, 2) = Matrix2d::Identity();
      F.block<2, 2>(2, 2) = Matrix2d::Identity() * m.decay;
      const double s = m.rand * d.norm() / std::sqrt(6.0);
      Matrix2d E = Matrix2d::Identity() * (s * s + 1e-6);
      if (m.kickable) E += Matrix2d::Identity() * (prior_.ball_kick_sigma * prior_.ball_kick_sigma);
      kick_possible_ = kick_possible_ || m.kickable;
      Q.block<2, 2>(0, 0) = E;
      Q.block<2, 2>(0, 2) = m.decay * E;
      Q.block<2, 2>(2, 0) = m.decay * E;
      Q.block<2, 2>(2, 2) = m.decay * m.decay * E;
      drift_ += d;
    } else {
      // p' = p + keep d + w, d' = keep d + w (d is the last displacement). With the body seen
      // lately, players mostly dash along it: p' = p + keep_body d + push u_body + w.
      const double keep = m.body ? prior_.keep_body : prior_.keep;
      if (m.body) push = geom::polar(prior_.body_push, *m.body);
      F.block<2, 2>(0, 2) = Matrix2d::Identity() * keep;
      F.block<2, 2>(2, 2) = Matrix2d::Identity() * keep;
      const Matrix2d W = d.norm() > 0.1 ? axis_cov(d, prior_.along, prior_.across)
                                        : Matrix2d::Identity() * prior_.still * prior_.still;
      Q << W, W, W, W;
      drift_ += v_anchor_ * drift_gain_;
      drift_gain_ *= m.decay;
    }
    x_ = F * x_;
    x_.head<2>() += push;
    x_.tail<2>() += push;
    P_ = F * P_ * F.transpose() + Q;
    if (collided_) {
      // After the collision the server has the ball touching us with -0.1 of its decayed
      // velocity (MPObject::_inc, then Stadium::collisions): a velocity known to a fraction of
      // a tenth of the old speed, and no longer tied to where the ball was. With the pre-collision
      // correlation kept, the next position (seen outside the cone, without dist_chg) had moved
      // it by the step's whole difference: on-ball decisions right after a collision with us had
      // the ball's velocity 0.08 m a cycle off (median), 0.96 (p90), 97 a match (dbg4).
      const double sv = 0.1 * m.decay * collided_speed * kCollisionVelShare + kCollisionVelFloor;
      P_.block<2, 2>(2, 2) = Matrix2d::Identity() * sv * sv;
      P_.block<2, 2>(0, 2).setZero();
      P_.block<2, 2>(2, 0).setZero();
    }
    guard();
  }

  void observe(const Sighting& s, const Motion& m) override {
    decay_ = m.decay;
    // 1. velocity measurement (linear): sharp across the line of sight, coarse along it.
    if (s.vel && finite(*s.vel)) {
      const double scale = ball_ ? 1.0 : 1.0 / std::max(0.05, m.decay);
      const Vec2 z = *s.vel * scale;
      const Matrix2d R = axis_cov(geom::polar(1.0, s.dir), s.vel_sigma_along * scale,
                                  s.vel_sigma_across * scale);
      const Matrix2d S = P_.block<2, 2>(2, 2) + R;
      const Eigen::Matrix<double, 4, 2> K = P_.block<4, 2>(0, 2) * S.inverse();
      const Vec2 innov = z - x_.tail<2>();
      // A velocity far off the prediction (a kick, a collision): take the measurement.
      if (innov.dot(S.inverse() * innov) > 25.0) {
        x_.tail<2>() = z;
        P_.block<2, 2>(2, 2) = R;
        P_.block<2, 2>(0, 2).setZero();
        P_.block<2, 2>(2, 0).setZero();
      } else {
        x_ += K * innov;
        P_ -= K * P_.block<2, 4>(2, 0);
      }
      guard();
    }
    // 2. position: the prior cut to the sighting region intersected with the reach region.
    const ConvexPolygon sector = s.region();
    ConvexPolygon domain = sector.intersect(reach_region(m));
    if (domain.area() <= 0) domain = sector;
    // With gaussian_see the region is a confidence band and the printed distance weights it.
    const Vec2 mu = x_.head<2>();
    const Matrix2d Pxx = P_.block<2, 2>(0, 0);
    const LogLikelihood lik = s.log_likelihood();
    Moments mo = truncated_moments(domain, mu, Pxx, s.dir, false, &lik);
    if (!mo.ok) mo = truncated_moments(sector, mu, Pxx, s.dir, false, &lik);
    if (!mo.ok) {
      // Nowhere near the prediction: kicked (or we had lost it). A ball seen a cycle or two ago
      // moved from there to here: that step is its new velocity. Started at rest instead, a
      // shot kicked from 3 m in front of our goalie, outside his cone, left him with no
      // velocity, and the ball was out of his sight until it was in the goal.
      const Vec2 before = p_anchor_;
      const Matrix2d P0 = P_anchor_.block<2, 2>(0, 0);
      const int k = k_;
      const Vec2 v_collided = x_.tail<2>();
      const Matrix2d P_collided = P_.block<2, 2>(2, 2);
      const bool collided = collided_;
      reset(s, m);
      if (ball_ && !s.vel) {
        if (collided) {  // it hit us: the reversed velocity, not the step that brought it here
          x_.tail<2>() = v_collided;
          P_.block<2, 2>(2, 2) = P_collided;
          guard();
        } else {
          velocity_from_step(before, P0, k, m);
        }
      }
      collided_ = false;
      return;
    }
    // Moments of the joint: the displacement follows the position through their correlation.
    const Eigen::Matrix<double, 2, 2> K = P_.block<2, 2>(2, 0) * Pxx.inverse();
    x_.tail<2>() += K * (mo.mean - mu);
    const Matrix2d Pdd = P_.block<2, 2>(2, 2) - K * P_.block<2, 2>(0, 2) + K * mo.cov * K.transpose();
    x_.head<2>() = mo.mean;
    P_.block<2, 2>(0, 0) = mo.cov;
    P_.block<2, 2>(2, 0) = K * mo.cov;
    P_.block<2, 2>(0, 2) = (K * mo.cov).transpose();
    P_.block<2, 2>(2, 2) = Pdd;
    guard();
    anchor(sector.intersect(domain).empty() ? sector : domain);
    collided_ = false;
  }

  // A heard position is a region too (a disc of the speaker's error and the codec's step): a
  // prediction it agrees with is narrowed by it (Kalman), one it contradicts (the ball was
  // kicked out of sight, or we lost it) is dropped for it. The region then starts from it.
  void hear(const Vec2& pos, double sigma, const std::optional<Vec2>& vel, bool may_replace) override {
    if (!finite(pos) || !(sigma > 0)) return;
    const Vec2 innov = pos - x_.head<2>();
    const Matrix2d S = P_.block<2, 2>(0, 0) + Matrix2d::Identity() * sigma * sigma;
    const std::optional<Vec2> v =
        vel && finite(*vel) ? std::optional<Vec2>(ball_ ? *vel : Vec2(*vel / std::max(0.05, decay_))) : std::nullopt;
    if (innov.dot(S.inverse() * innov) > kHeardGate) {
      if (!may_replace) return;
      place(pos, sigma);
      if (v) x_.tail<2>() = *v;
      P_.block<2, 2>(2, 2) = Matrix2d::Identity() * (v ? kHeardVelSigma * kHeardVelSigma : ball_ ? 1.0 : 0.36);
      return;
    }
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H.block<2, 2>(0, 0) = Matrix2d::Identity();
    const Eigen::Matrix<double, 4, 2> K = P_ * H.transpose() * S.inverse();
    x_ += K * innov;
    P_ -= K * H * P_;
    if (v) {  // the speaker's velocity: sharper than ours unless we saw it ourselves
      const Matrix2d Sv = P_.block<2, 2>(2, 2) + Matrix2d::Identity() * kHeardVelSigma * kHeardVelSigma;
      const Eigen::Matrix<double, 4, 2> Kv = P_.block<4, 2>(0, 2) * Sv.inverse();
      x_ += Kv * (*v - x_.tail<2>());
      P_ -= Kv * P_.block<2, 4>(2, 0);
    }
    guard();
    const double r = 2.5 * std::sqrt(std::max(1e-6, 0.5 * P_.block<2, 2>(0, 0).trace())) + 0.05;
    anchor(ConvexPolygon::circle(x_.head<2>(), r, 8));
  }

  void relocate(const Vec2& pos, double sigma) override {
    if (!finite(pos)) return;
    const Vec2 shift = pos - x_.head<2>();
    x_.head<2>() = pos;
    P_.block<2, 2>(0, 0) += Matrix2d::Identity() * sigma * sigma;
    region_ = region_.translated(shift);
    guard();
  }

  void place(const Vec2& pos, double sigma) override {
    if (!finite(pos) || !(sigma >= 0)) return;
    x_ << pos.x(), pos.y(), 0.0, 0.0;
    P_ = Mat4::Zero();
    P_.block<2, 2>(0, 0) = Matrix2d::Identity() * (sigma * sigma + 1e-4);
    P_.block<2, 2>(2, 2) = Matrix2d::Identity() * 1e-4;
    guard();
    anchor(ConvexPolygon::circle(pos, 2.0 * sigma + 0.01, 8));
  }

  Vec2 pos() const override { return x_.head<2>(); }
  Vec2 vel() const override { return ball_ ? Vec2(x_.tail<2>()) : Vec2(x_.tail<2>() * decay_); }
  double pos_sigma() const override { return std::sqrt(std::max(0.0, 0.5 * P_.block<2, 2>(0, 0).trace())); }
  double vel_sigma() const override {
    const double v = std::sqrt(std::max(0.0, 0.5 * P_.block<2, 2>(2, 2).trace()));
    return ball_ ? v : v * decay_;
  }
  ConvexPolygon region() const override { return region_.translated(drift_); }

 private:
  // After a reset on a ball seen `k` cycles after `from` (error `P0`): the velocity that carries
  // it from there to here, with a kick at the first of those steps (p_k = p_0 + v (1 + .. +
  // d^(k-1)), printed velocity v d^k). Two cycles leave the kick's cycle unknown: a wider error.
  void velocity_from_step(const Vec2& from, const Matrix2d& P0, int k, const Motion& m) {
    if (k < 1 || k > 2) return;
    const double d = m.decay;
    const double f = k == 1 ? d : d * d / (1.0 + d);
    const Vec2 v = (x_.head<2>() - from) * f;
    if (!finite(v) || v.norm() > m.speed_max * d + 0.3) return;  // no kick moves it that far
    const Matrix2d Pp = P_.block<2, 2>(0, 0);
    x_.tail<2>() = v;
    P_.block<2, 2>(2, 2) = (Pp + P0) * f * f + Matrix2d::Identity() * (k == 1 ? 1e-4 : 0.09);
    P_.block<2, 2>(0, 2) = Pp * f;
    P_.block<2, 2>(2, 0) = Pp * f;
    guard();
    anchor(region_);  // the reset's anchor, with this velocity
  }

  // The worst-case region after k_ cycles: the last region moved by the drift and grown by the
  // reach of k_ cycles (players) or by the movement noise, velocity error and kicks (ball).
  ConvexPolygon reach_region(const Motion& m) const {
    if (region_.empty() || k_ <= 0) return ConvexPolygon::circle(x_.head<2>(), 200.0, 8);
    const double sv = std::sqrt(std::max(0.0, 0.5 * P_anchor_.block<2, 2>(2, 2).trace()));
    if (ball_) {
      double grow = 0.05 + 4.0 * sv * k_ + m.rand * 3.0 * k_;
      if (kick_possible_) grow += 3.0 * k_;
      return region_.translated(drift_).minkowski(ConvexPolygon::circle(Vec2(0, 0), grow, 16));
    }
    if (!m.reach) return region_.minkowski(ConvexPolygon::circle(Vec2(0, 0), 1.2 * k_, 16));
    const double vel_err = 4.0 * sv * m.decay * k_;
    if (vel_err > m.reach->unknown(k_)) {
      return region_.minkowski(ConvexPolygon::circle(Vec2(0, 0), m.reach->unknown(k_) + 0.05, 16));
    }
    const ConvexPolygon dash = m.body && m.body_age <= 1 ? m.reach->shape_with_body(k_, *m.body) : m.reach->shape(k_);
    return region_.translated(drift_)
        .minkowski(dash)
        .minkowski(ConvexPolygon::circle(Vec2(0, 0), vel_err + 0.05, 8));
  }

  void anchor(const ConvexPolygon& r) {
    region_ = r.size() > 40 ? ConvexPolygon::hull(r.vertices()) : r;
    P_anchor_ = P_;
    p_anchor_ = x_.head<2>();
    v_anchor_ = ball_ ? Vec2(x_.tail<2>()) : Vec2(x_.tail<2>() * decay_);
    drift_ = Vec2(0, 0);
    drift_gain_ = 1.0;
    k_ = 0;
    kick_possible_ = false;
  }

  void reset(const Sighting& s, const Motion& m) {
    const ConvexPolygon sector = s.region();
    const LogLikelihood lik = s.log_likelihood();
    const Moments mo = truncated_moments(sector, s.centre(), Matrix2d::Identity(), s.dir, true, &lik);
    x_.head<2>() = mo.ok ? mo.mean : s.centre();
    P_ = Mat4::Zero();
    P_.block<2, 2>(0, 0) = mo.ok ? mo.cov : Matrix2d::Identity() * 0.25;
    if (s.vel && finite(*s.vel)) {
      const double scale = ball_ ? 1.0 : 1.0 / std::max(0.05, m.decay);
      x_.tail<2>() = *s.vel * scale;
      P_.block<2, 2>(2, 2) = axis_cov(geom::polar(1.0, s.dir), s.vel_sigma_along * scale,
                                      s.vel_sigma_across * scale);
    } else {
      x_.tail<2>().setZero();
      const double sv = ball_ ? 1.5 : 0.6;
      P_.block<2, 2>(2, 2) = Matrix2d::Identity() * sv * sv;
    }
    guard();
    anchor(sector);
  }

  // Keeps the state finite and the covariance symmetric and positive.
  void guard() {
    if (!x_.allFinite() || !P_.allFinite()) {
      x_.tail<2>().setZero();
      if (!x_.head<2>().allFinite()) x_.head<2>().setZero();
      P_ = Mat4::Identity();
    }
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    for (int i = 0; i < 4; ++i) P_(i, i) = std::max(P_(i, i), 1e-8);
  }

  bool ball_;
  double decay_;
  Prior prior_;
  Vec4 x_ = Vec4::Zero();
  Mat4 P_ = Mat4::Identity();
  Mat4 P_anchor_ = Mat4::Identity();
  ConvexPolygon region_;  // region at the last sighting
  Vec2 p_anchor_{0, 0};   // the estimate then
  Vec2 v_anchor_{0, 0};   // post-decay velocity then
  Vec2 drift_{0, 0};      // drift of the velocity since then
  double drift_gain_ = 1.0;
  int k_ = 0;             // cycles since the last sighting
  bool kick_possible_ = false;
  bool collided_ = false;  // the last step was a collision with us (ball)
};

}  // namespace

std::unique_ptr<TrackFilter> make_filter(Estimator e, const Sighting& first, const Motion& m) {
  if (e == Estimator::kBaseline) return std::make_unique<BaselineFilter>(first);
  return std::make_unique<DenoiserFilter>(first, m);
}

}  // namespace parallax::world
