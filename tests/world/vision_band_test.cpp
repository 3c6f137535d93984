// Band inversion checked exhaustively against the forward quantisation formula.
#include "world/vision_band.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parallax::world {
namespace {

void check_no_focus(double q, double step) {
  int n = 0;
  for (double d = 0.0; d <= 125.0; d += step, ++n) {
    const double printed = printed_distance(d, d, q);
    const Band b = invert_distance(printed, q);
    ASSERT_TRUE(b.contains(d, 1e-9)) << "d=" << d << " printed=" << printed << " band=[" << b.lo
                                     << "," << b.hi << "]";
    // Tight: both ends print the same value (just inside them).
    if (b.lo > 1e-6) {
      EXPECT_NEAR(printed_distance(b.lo + 1e-7, b.lo + 1e-7, q), printed, 1e-9) << d;
      EXPECT_NE(printed_distance(b.lo - 1e-6, b.lo - 1e-6, q), printed) << d;
    }
    EXPECT_NEAR(printed_distance(b.hi - 1e-7, b.hi - 1e-7, q), printed, 1e-9) << d;
    EXPECT_NE(printed_distance(b.hi + 1e-6, b.hi + 1e-6, q), printed) << d;
  }
  EXPECT_GT(n, 10000);
}

TEST(VisionBand, InvertsPlayerStepExactly) { check_no_focus(0.1, 0.0031); }
TEST(VisionBand, InvertsFlagStepExactly) { check_no_focus(0.01, 0.0031); }

TEST(VisionBand, KnownValue) {
  // rcssserver-facts.md: d = 50 prints 49.4.
  EXPECT_NEAR(printed_distance(50, 50, 0.1), 49.4, 1e-9);
  const Band b = invert_distance(49.4, 0.1);
  EXPECT_NEAR(b.lo, std::exp(3.85), 1e-6);
  EXPECT_NEAR(b.hi, std::exp(3.95), 1e-6);
}

void check_focus(double q, const geom::Vec2& focus) {
  for (double d = 0.0; d <= 125.0; d += 0.0137) {
    for (double dir : {-40.0, -7.3, 0.0, 12.0, 44.0}) {
      // True direction anywhere within the printed degree.
      for (double off : {-0.49, 0.0, 0.49}) {
        const geom::Vec2 p = geom::polar(d, dir + off);
        const double fd = (p - focus).norm();
        const double printed = printed_distance(d, fd, q);
        const Band b = invert_distance_focus(printed, q, focus, dir, 0.5);
        ASSERT_TRUE(b.contains(d, 1e-7)) << "d=" << d << " dir=" << dir << " printed=" << printed
                                         << " [" << b.lo << "," << b.hi << "]";
      }
    }
  }
}

TEST(VisionBand, FocusBandContainsTruthPlayers) { check_focus(0.1, geom::Vec2(10, 2)); }
TEST(VisionBand, FocusBandContainsTruthFlags) { check_focus(0.01, geom::Vec2(30, -5)); }

TEST(VisionBand, FocusOnTheObjectNarrowsTheBand) {
  // Object at 20 m with the focus point on it: the band is about half the no-focus band.
  const geom::Vec2 obj = geom::polar(20.0, 10.0);
  const double printed = printed_distance(20.0, 0.0, 0.1);
  const Band wide = invert_distance(printed_distance(20.0, 20.0, 0.1), 0.1);
  const Band narrow = invert_distance_focus(printed, 0.1, obj, 10.0, 0.5);
  EXPECT_TRUE(narrow.contains(20.0));
  EXPECT_LT(narrow.width(), 0.65 * wide.width());
}

TEST(VisionBand, FocusAtSelfMatchesNoFocusClosely) {
  for (double d = 1; d < 100; d += 0.7) {
    const double printed = printed_distance(d, d, 0.1);
    const Band exact = invert_distance(printed, 0.1);
    const Band f = invert_distance_focus(printed, 0.1, geom::Vec2(0, 0), 0.0, 0.5);
    EXPECT_LE(f.lo, exact.lo + 1e-9);
    EXPECT_GE(f.hi, exact.hi - 1e-9);
  }
}

TEST(VisionBand, OddInputs) {
  const Band b = invert_distance(std::nan(""), 0.1);
  EXPECT_EQ(b.width(), 0.0);
  const Band z = invert_distance(0.0, 0.1);
  EXPECT_EQ(z.lo, 0.0);
  EXPECT_TRUE(z.contains(0.04));
  // A value the quantiser never prints (gaussian_see) still gives a band around it.
  const Band g = invert_distance(4.24902, 0.1);
  EXPECT_TRUE(g.contains(4.24902));
}

}  // namespace
}  // namespace parallax::world
