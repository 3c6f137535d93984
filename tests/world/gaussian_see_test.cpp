// v19 (gaussian_see): the confidence band and likelihood of a printed distance against samples
// drawn from rcssserver's own formula (visualsenderplayer.cpp, GaussianObservation), the
// velocity's errors, and the world model switched by (ok gaussian_see) estimating a still ball
// and its own position from noisy unrounded distances better than when it reads them as
// quantised.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "support/server_messages.h"
#include "world/truncated_gaussian.h"
#include "world/vision_band.h"
#include "world/world_model.h"

namespace parallax::world {
namespace {

using test::make_gaussian_see;
using test::parse;
using test::sb;

// Two-sided normal coverage of +-k sigma.
double coverage(double k) { return std::erf(k / std::sqrt(2.0)); }

// Share of samples whose band holds the true distance: objects at uniform distances and
// directions, the server's sigma and clipping, the direction rounded to a degree as printed.
struct CoverageRun {
  double rate, focus_rate;
  geom::Vec2 focus{0, 0};  // relative to the observer
  double k;
  int n = 100000;
  unsigned seed = 1;
};
double band_coverage(const CoverageRun& r) {
  std::mt19937 rng(r.seed);
  std::uniform_real_distribution<double> dist(0.3, 60.0), dir(-60.0, 60.0);
  int hits = 0;
  for (int i = 0; i < r.n; ++i) {
    const double d = dist(rng), a = dir(rng);
    const geom::Vec2 p = geom::polar(d, a);
    const double fd = (p - r.focus).norm();
    GaussianDistance g;
    g.printed = test::gaussian_distance(d, fd, r.rate, r.focus_rate, rng);
    g.rate = r.rate;
    g.focus_rate = r.focus_rate;
    g.focus = r.focus;
    hits += gaussian_band(g, std::rint(a), 0.5, r.k).contains(d, 1e-12);
  }
  return static_cast<double>(hits) / r.n;
}

// Four binomial standard deviations of a share p over n samples.
double tol(double p, int n) { return 4.0 * std::sqrt(p * (1 - p) / n) + 1e-4; }

TEST(GaussianBand, BallAndPlayerBandsHoldTheTruthAsOftenAsKSigmaShould) {
  // Without a focus point the band is exact: its coverage is the normal's, at any k.
  for (double k : {1.0, 2.0, kGaussianBandK}) {
    const double c = band_coverage({0.0125, 0.0125, {0, 0}, k});
    EXPECT_NEAR(c, coverage(k), tol(coverage(k), 100000)) << "k=" << k;
  }
}

TEST(GaussianBand, FlagBandsHoldTheTruthAsOftenAsKSigmaShould) {
  for (double k : {1.0, 2.0, kGaussianFlagBandK}) {
    const double c = band_coverage({0.00125, 0.00125, {0, 0}, k});
    EXPECT_NEAR(c, coverage(k), tol(coverage(k), 100000)) << "k=" << k;
  }
}

TEST(GaussianBand, FocusBandsAreSupersetsButNotMuchWider) {
  // With a focus point fd varies over the direction band: the band bounds it from above, so it
  // holds the truth at least as often as k sigma, and no more often than k + 0.3 sigma would.
  for (const geom::Vec2& focus : {geom::Vec2(10, 2), geom::Vec2(30, -20), geom::Vec2(0.5, 0)}) {
    for (double k : {1.0, kGaussianBandK}) {
      const double c = band_coverage({0.0125, 0.0125, focus, k});
      EXPECT_GE(c, coverage(k) - tol(coverage(k), 100000)) << focus.transpose() << " k=" << k;
      EXPECT_LE(c, coverage(k + 0.3) + tol(coverage(k + 0.3), 100000)) << focus.transpose() << " k=" << k;
    }
  }
}

TEST(GaussianBand, ClosedFormWithoutFocusAndClippedAtZero) {
  GaussianDistance g;
  g.printed = 20.0;
  g.rate = 0.0125;
  g.focus_rate = 0.0125;
  const Band b = gaussian_band(g, 0.0, 0.5, 3.0);
  EXPECT_NEAR(b.lo, 20.0 / (1 + 3 * 0.025), 1e-12);
  EXPECT_NEAR(b.hi, 20.0 / (1 - 3 * 0.025), 1e-12);
  // The focus point far away: a printed 0 allows a small true distance, and the band starts at 0.
  g.printed = 0.0;
  g.focus = geom::Vec2(30, 0);
  const Band z = gaussian_band(g, 90.0, 0.5, 3.0);
  EXPECT_EQ(z.lo, 0.0);
  EXPECT_GT(z.hi, 0.5);
  EXPECT_LT(z.hi, 2.0);
  EXPECT_TRUE(std::isfinite(g.log_likelihood(geom::Vec2(0, 1))));
  EXPECT_GT(g.log_likelihood(geom::Vec2(0, 0.1)), g.log_likelihood(geom::Vec2(0, 1.0)));
}

TEST(GaussianBand, LikelihoodPeaksAtThePrintedDistance) {
  GaussianDistance g;
  g.printed = 30.0;
  g.rate = 0.0125;
  g.focus_rate = 0.0125;
  double best = -1e300, best_d = 0;
  for (double d = 25; d < 35; d += 0.001) {
    const double l = g.log_likelihood(geom::Vec2(d, 0));
    if (l > best) best = l, best_d = d;
  }
  // The maximum of N(30; d, 0.025 d) over d lies just below 30 (the 1/sigma factor).
  EXPECT_NEAR(best_d, 30.0, 0.05);
  // One sigma away costs half a unit of log-likelihood (plus the sigma's own change).
  EXPECT_NEAR(g.log_likelihood(geom::Vec2(30, 0)) - g.log_likelihood(geom::Vec2(30 / (1 - 0.025), 0)), 0.5,
              0.06);
}

TEST(TruncatedMomentsLikelihood, ALikelihoodNarrowerThanTheCellsIsResolved) {
  // A 4 m x 4 m region, a flat prior, a likelihood of sigma 1.5 cm at (0.537, -0.291): the first
  // grid's cells are 33 cm and 44 cm, the zooms find the peak and its width.
  const geom::ConvexPolygon box = geom::ConvexPolygon::hull(
      {geom::Vec2(-2, -2), geom::Vec2(2, -2), geom::Vec2(2, 2), geom::Vec2(-2, 2)});
  const geom::Vec2 peak(0.537, -0.291);
  const double s = 0.015;
  const LogLikelihood lik = [&](const geom::Vec2& p) { return -0.5 * (p - peak).squaredNorm() / (s * s); };
  const Moments m = truncated_moments(box, geom::Vec2(0, 0), Eigen::Matrix2d::Identity(), 0.0, true, &lik);
  ASSERT_TRUE(m.ok);
  EXPECT_LT((m.mean - peak).norm(), 0.005);
  EXPECT_NEAR(std::sqrt(m.cov(0, 0)), s, 0.006);
  EXPECT_NEAR(std::sqrt(m.cov(1, 1)), s, 0.006);
  // log_mass is the log of the likelihood's integral, 2 pi s^2, whatever the zoom.
  EXPECT_NEAR(m.log_mass, std::log(2 * geom::kPi * s * s), 0.15);
  // An empty likelihood is the plain truncated prior.
  const LogLikelihood none;
  const Moments a = truncated_moments(box, peak, Eigen::Matrix2d::Identity() * 0.01, 0.0, false, &none);
  const Moments b = truncated_moments(box, peak, Eigen::Matrix2d::Identity() * 0.01, 0.0, false);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.log_mass, b.log_mass);
}

// GaussianObservation::calcVel, for a relative velocity v_rel (global) of an object at p (relative
// to the observer): dist_chg and dir_chg as printed, from the noisy printed distance.
void server_gaussian_vel(const geom::Vec2& v_rel, const geom::Vec2& p, double printed, double& dist_chg,
                         double& dir_chg) {
  const double d = p.norm();
  const geom::Vec2 e = p / d;
  const double raw = v_rel.dot(e);
  double dc = (v_rel.y() * e.x() - v_rel.x() * e.y()) / d * geom::kRad2Deg;
  dir_chg = dc == 0.0 ? 0.0 : quantize(dc, 0.1);
  dist_chg = quantize(raw * (printed / d), 0.01);
}

TEST(GaussianVelocity, ErrorsMatchTheirSigmas) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dist(2.0, 50.0), dir(-45.0, 45.0), vel(-2.5, 2.5);
  double z2_along = 0, z2_across = 0, e_along = 0, e_quant_sigma = 0;
  int over4 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double d = dist(rng), a = dir(rng);
    const geom::Vec2 p = geom::polar(d, a), v(vel(rng), vel(rng));
    const double printed = test::gaussian_distance(d, d, 0.0125, 0.0125, rng);
    double dist_chg, dir_chg;
    server_gaussian_vel(v, p, printed, dist_chg, dir_chg);
    const RelVelocity rv = relative_velocity_gaussian(printed, dist_chg, dir_chg, 0.025);
    // The truth in the sight frame (x along the line of sight).
    const geom::Vec2 truth = geom::rotate(v, -a);
    const double ea = rv.v.x() - truth.x(), ec = rv.v.y() - truth.y();
    z2_along += ea * ea / (rv.sigma_along * rv.sigma_along);
    z2_across += ec * ec / (rv.sigma_across * rv.sigma_across);
    over4 += std::fabs(ea) > 4 * rv.sigma_along || std::fabs(ec) > 4 * rv.sigma_across;
    e_along += std::fabs(ea);
    e_quant_sigma += relative_velocity(printed, dist_chg, dir_chg).sigma_along;
  }
  // Calibrated: mean squared z-scores about one (the floor makes them a little smaller).
  EXPECT_GT(z2_along / n, 0.3);
  EXPECT_LT(z2_along / n, 1.2);
  EXPECT_GT(z2_across / n, 0.3);
  EXPECT_LT(z2_across / n, 1.2);
  EXPECT_LT(over4, n / 500);
  // The radial speed is far sharper than the quantised model's sigma claims.
  EXPECT_LT(e_along / n, 0.2 * e_quant_sigma / n);
}

// ------------------------------------------------------------------------------ world model

TEST(GaussianSeeSwitch, OkGaussianSeeSwitchesTheWorldModelUntilTheNextInit) {
  WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 before_kick_off)"));
  EXPECT_FALSE(wm.gaussian_see());
  wm.on_message(parse("(ok synch_see)"));
  EXPECT_FALSE(wm.gaussian_see());
  wm.on_message(parse("(ok gaussian_see)"));
  EXPECT_TRUE(wm.gaussian_see());
  wm.on_message(parse(sb(1)));
  EXPECT_TRUE(wm.gaussian_see());
  // A copy keeps it (the decision's look-ahead copies the world model).
  WorldModel copy = wm;
  EXPECT_TRUE(copy.gaussian_see());
  wm.on_message(parse("(init l 8 before_kick_off)"));
  EXPECT_FALSE(wm.gaussian_see());
}

// The see with its ball item replaced by `ball` ("" drops the ball).
std::string with_ball(std::string s, const std::string& ball) {
  const auto at = s.find(" ((b) ");
  const auto end = s.find(')', s.find(')', at + 3) + 1);
  return s.replace(at, end - at + 1, ball);
}

// Depth (extent along x) of the ball's region after one sighting straight ahead.
double ball_region_depth(const WorldModel& wm) {
  double lo = 1e9, hi = -1e9;
  const geom::ConvexPolygon region = wm.ball_region();
  for (const auto& v : region.vertices()) lo = std::min(lo, v.x()), hi = std::max(hi, v.x());
  return hi - lo;
}

TEST(GaussianSeeSwitch, TheSwitchChangesHowADistanceIsRead) {
  // One ball sighting printed 20.1 m: quantised, its band is Q(d) = e^3.0's, [e^2.95, e^3.05]
  // (2.0 m deep); gaussian, the k-sigma band of 0.025 d, [20.1 / (1 + k c), 20.1 / (1 - k c)]
  // (2.5 m at k = 2.5). Both widened by the self margin at each end.
  auto depth = [](bool gaussian) {
    WorldModel wm("Parallax");
    wm.on_message(parse("(init l 7 play_on)"));
    if (gaussian) wm.on_message(parse("(ok gaussian_see)"));
    std::mt19937 rng(3);
    for (int t = 1; t <= 3; ++t) {
      wm.on_message(parse(sb(t)));
      const std::string s = make_gaussian_see(t, geom::Vec2(-10, 3), 0.0, geom::Vec2(10, 3), rng);
      // Two sees without the ball to localise, then the ball's first sighting.
      wm.on_message(parse(with_ball(s, t == 3 ? " ((b) 20.1 0)" : "")));
    }
    return ball_region_depth(wm);
  };
  const double q = depth(false), g = depth(true);
  const double kc = kGaussianBandK * 0.025;
  EXPECT_NEAR(q, std::exp(3.05) - std::exp(2.95), 0.2);
  EXPECT_NEAR(g, 20.1 / (1 - kc) - 20.1 / (1 + kc), 0.2);
  EXPECT_NEAR(g - q, 20.1 / (1 - kc) - 20.1 / (1 + kc) - (std::exp(3.05) - std::exp(2.95)), 0.05);
}

TEST(GaussianSeeSwitch, UsesOwnTypesNoiseRates) {
  // Our type 3 with four times the default dist_noise_rate: the ball band is about four times
  // deeper than with type 0's rate (the server uses the observer's own type, calcDist).
  auto depth = [](bool big) {
    WorldModel wm("Parallax");
    wm.on_message(parse("(init l 7 play_on)"));
    wm.on_message(parse("(player_type (id 3)(dist_noise_rate 0.05)(focus_dist_noise_rate 0.05))"));
    if (big) wm.on_message(parse("(change_player_type 7 3)"));
    wm.on_message(parse("(ok gaussian_see)"));
    std::mt19937 rng(5);
    wm.on_message(parse(sb(1)));
    wm.on_message(parse(with_ball(make_gaussian_see(1, geom::Vec2(-10, 3), 0.0, geom::Vec2(10, 3), rng), " ((b) 20 0)")));
    return ball_region_depth(wm);
  };
  // k sigma of 0.025 d and of 0.1 d: [20 / (1 + k c), 20 / (1 - k c)] for each c.
  auto band = [](double c) { return 20 / (1 - kGaussianBandK * c) - 20 / (1 + kGaussianBandK * c); };
  EXPECT_NEAR(depth(false), band(0.025), 0.2);
  EXPECT_NEAR(depth(true), band(0.1), 0.3);
}

// A still ball and a still observer, 30 sees with gaussian_see distances from the server's formula
// (fixed seeds): the same messages read the gaussian way (after (ok gaussian_see)) and read as
// quantised values.
struct StillRun {
  double ball_err = 0;  // at the last cycle
  double self_err = 0;  // mean over cycles 5..30
};
StillRun still_run(bool gaussian, unsigned seed, const geom::Vec2& me, const geom::Vec2& ball) {
  WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  if (gaussian) wm.on_message(parse("(ok gaussian_see)"));
  std::mt19937 rng(seed);
  StillRun r;
  int n = 0;
  for (int t = 1; t <= 30; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_gaussian_see(t, me, 0.0, ball, rng)));
    wm.on_commands_sent({});
    if (t >= 5) r.self_err += geom::dist(wm.self().pos, me), ++n;
  }
  r.self_err /= n;
  r.ball_err = geom::dist(wm.ball().pos, ball);
  return r;
}

TEST(GaussianSeeWorldModel, StillBallAndSelfFromNoisyUnroundedDistances) {
  const geom::Vec2 me(10.3, -5.2), ball(25.0, 1.0);  // the ball about 16 m away
  double g_ball = 0, q_ball = 0, g_self = 0, q_self = 0, g_ball_max = 0;
  const int seeds = 20;
  for (unsigned s = 1; s <= seeds; ++s) {
    const StillRun g = still_run(true, s, me, ball), q = still_run(false, s, me, ball);
    g_ball += g.ball_err, q_ball += q.ball_err, g_self += g.self_err, q_self += q.self_err;
    g_ball_max = std::max(g_ball_max, g.ball_err);
  }
  g_ball /= seeds, q_ball /= seeds, g_self /= seeds, q_self /= seeds;
  const std::string measured = "ball gaussian " + std::to_string(g_ball) + " (max " + std::to_string(g_ball_max) +
                               ") quantised " + std::to_string(q_ball) + "; self gaussian " +
                               std::to_string(g_self) + " quantised " + std::to_string(q_self);
  // Ball: one sighting's radial sigma is 0.4 m at 16 m and 30 of them average it to about
  // 0.07 m; across, the still observer's rounded direction (up to 0.14 m) and the self error
  // remain. Measured 0.093 (max 0.19) against 0.137 read as quantised; 0.18 when the filter
  // ignores the likelihood and keeps only the band.
  EXPECT_LT(g_ball, 0.13) << measured;
  EXPECT_LT(g_ball_max, 0.3) << measured;
  EXPECT_LT(g_ball, 0.8 * q_ball) << measured;
  // Self: the flags are all ahead, so the error left is across, from the rounded directions that
  // a still observer sees alike every cycle. Measured 0.052 against 0.090 read as quantised
  // (0.149 with the flag bands but not their likelihood).
  EXPECT_LT(g_self, 0.07) << measured;
  EXPECT_LT(g_self, 0.8 * q_self) << measured;
}

TEST(GaussianSeeWorldModel, RollingBallVelocityFromGaussianDistChg) {
  // A ball rolling away and sideways from a still observer, seen every cycle closer than 20 m
  // (dist_chg and dir_chg printed as GaussianObservation::calcVel does): the velocity estimate
  // follows the truth within a few cm per cycle.
  const geom::Vec2 me(-20.0, 0.0);
  double err = 0;
  int n = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    WorldModel wm("Parallax");
    wm.on_message(parse("(init l 7 play_on)"));
    wm.on_message(parse("(ok gaussian_see)"));
    std::mt19937 rng(seed);
    geom::Vec2 ball(-15.0, 1.0), vel(0.9, 0.4);
    for (int t = 1; t <= 12; ++t) {
      wm.on_message(parse(sb(t)));
      wm.on_message(parse(make_gaussian_see(t, me, 0.0, ball, rng, {}, vel)));
      wm.on_commands_sent({});
      if (t >= 4) err += geom::dist(wm.ball().vel, vel), ++n;
      ball += vel;
      vel *= 0.94;
    }
  }
  EXPECT_LT(err / n, 0.05);
}

}  // namespace
}  // namespace parallax::world
