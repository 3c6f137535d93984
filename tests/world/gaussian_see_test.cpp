// v19 (gaussian_see): the confidence band and likelihood of a printed distance against samples
// drawn from rcssserver's own formula (visualsenderplayer.cpp, GaussianObservation), the
// quadrature resolving a narrow likelihood, and the velocity's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "support/server_messages.h"
#include "world/truncated_gaussian.h"
#include "world/vision_band.h"

namespace parallax::world {
namespace {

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

}  // namespace
}  // namespace parallax::world
