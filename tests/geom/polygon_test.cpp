// Convex polygon clipping, Minkowski sums, area and centroid against hand-computed cases.
#include "geom/polygon.h"

#include <gtest/gtest.h>

namespace parallax::geom {
namespace {

TEST(ConvexPolygon, AreaAndCentroidOfBoxAndTriangle) {
  const auto b = ConvexPolygon::box(Vec2(0, 0), Vec2(2, 1));
  EXPECT_DOUBLE_EQ(b.area(), 2.0);
  EXPECT_NEAR(b.centroid().x(), 1.0, 1e-12);
  EXPECT_NEAR(b.centroid().y(), 0.5, 1e-12);
  // Clockwise input is reordered.
  const ConvexPolygon t({Vec2(0, 0), Vec2(0, 3), Vec2(3, 0)});
  EXPECT_DOUBLE_EQ(t.area(), 4.5);
  EXPECT_NEAR(t.centroid().x(), 1.0, 1e-12);
  EXPECT_NEAR(t.centroid().y(), 1.0, 1e-12);
}

TEST(ConvexPolygon, CentroidFarFromOriginIsStable) {
  const auto b = ConvexPolygon::box(Vec2(1e6, 1e6), Vec2(1e6 + 0.01, 1e6 + 0.02));
  EXPECT_NEAR(b.centroid().x(), 1e6 + 0.005, 1e-7);
  EXPECT_NEAR(b.area(), 2e-4, 1e-9);
}

TEST(ConvexPolygon, IntersectionOfOverlappingBoxes) {
  const auto a = ConvexPolygon::box(Vec2(0, 0), Vec2(2, 2));
  const auto b = ConvexPolygon::box(Vec2(1, 1), Vec2(3, 4));
  const auto c = a.intersect(b);
  EXPECT_NEAR(c.area(), 1.0, 1e-12);
  EXPECT_NEAR(c.centroid().x(), 1.5, 1e-12);
  EXPECT_NEAR(c.centroid().y(), 1.5, 1e-12);
  EXPECT_TRUE(a.intersect(ConvexPolygon::box(Vec2(5, 5), Vec2(6, 6))).empty());
}

TEST(ConvexPolygon, TriangleCutByHalfPlane) {
  // Triangle (0,0),(4,0),(0,4) clipped to x <= 2: a trapezoid of area 8 - 2 = 6.
  const ConvexPolygon t({Vec2(0, 0), Vec2(4, 0), Vec2(0, 4)});
  const auto c = t.clip_halfplane(Vec2(1, 0), 2.0);
  EXPECT_NEAR(c.area(), 6.0, 1e-12);
  // Centroid x: (8*4/3 - 2*(2+2/3)) / 6 = (32/3 - 16/3)/6 = 8/9.
  EXPECT_NEAR(c.centroid().x(), 8.0 / 9.0, 1e-12);
}

TEST(ConvexPolygon, MinkowskiSumOfBoxes) {
  const auto a = ConvexPolygon::box(Vec2(0, 0), Vec2(2, 1));
  const auto b = ConvexPolygon::box(Vec2(-1, -1), Vec2(1, 1));
  const auto s = a.minkowski(b);
  EXPECT_NEAR(s.area(), 4.0 * 3.0, 1e-12);
  EXPECT_NEAR(s.centroid().x(), 1.0, 1e-12);
  EXPECT_NEAR(s.centroid().y(), 0.5, 1e-12);
  EXPECT_EQ(s.size(), 4u + 0u * 4u);  // parallel edges merge into one
}

TEST(ConvexPolygon, MinkowskiSumOfTriangleAndBox) {
  // Area(A+B) = area A + area B + mixed term; for a right triangle (legs 1) and a unit box:
  // 0.5 + 1 + perimeter-projection term 2 = 3.5.
  const ConvexPolygon t({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)});
  const auto b = ConvexPolygon::box(Vec2(0, 0), Vec2(1, 1));
  const auto s = t.minkowski(b);
  EXPECT_NEAR(s.area(), 3.5, 1e-12);
  EXPECT_EQ(s.size(), 5u);
  // A point summed with a polygon is a translation.
  const auto p = ConvexPolygon({Vec2(3, 4)}).minkowski(b);
  EXPECT_NEAR(p.area(), 1.0, 1e-12);
  EXPECT_NEAR(p.centroid().x(), 3.5, 1e-12);
}

TEST(ConvexPolygon, CircleContainsDisc) {
  const auto c = ConvexPolygon::circle(Vec2(1, 1), 2.0, 16);
  for (int i = 0; i < 360; ++i) EXPECT_TRUE(c.contains(Vec2(1, 1) + polar(2.0, i), 1e-9));
  EXPECT_GT(c.area(), kPi * 4);
  EXPECT_LT(c.area(), kPi * 4 * 1.03);
}

TEST(ConvexPolygon, SectorContainsAnnularSector) {
  const auto s = ConvexPolygon::sector(Vec2(0, 0), 9.5, 10.5, 29.5, 30.5);
  for (double r = 9.5; r <= 10.5; r += 0.05)
    for (double a = 29.5; a <= 30.5; a += 0.05) EXPECT_TRUE(s.contains(polar(r, a), 1e-9));
  EXPECT_FALSE(s.contains(polar(10.6, 30)));
  EXPECT_FALSE(s.contains(polar(10, 31)));
  // Area close to the exact annular sector's (pi (R^2 - r^2) / 360).
  EXPECT_NEAR(s.area(), kPi * (10.5 * 10.5 - 9.5 * 9.5) / 360.0, 1e-3);
}

TEST(ConvexPolygon, HullDropsInteriorPoints) {
  const auto h = ConvexPolygon::hull({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.5, 0.5)});
  EXPECT_EQ(h.size(), 4u);
  EXPECT_NEAR(h.area(), 1.0, 1e-12);
}

TEST(ConvexPolygon, DegenerateInputsDoNotCrash) {
  ConvexPolygon e;
  EXPECT_EQ(e.area(), 0.0);
  EXPECT_TRUE(e.intersect(ConvexPolygon::box(Vec2(0, 0), Vec2(1, 1))).empty());
  const ConvexPolygon nan({Vec2(std::nan(""), 0), Vec2(1, 1)});
  EXPECT_EQ(nan.size(), 1u);
  const auto seg = ConvexPolygon({Vec2(0, 0), Vec2(2, 0)});
  EXPECT_EQ(seg.area(), 0.0);
  EXPECT_NEAR(seg.centroid().x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace parallax::geom

namespace parallax::geom {
namespace {

TEST(ClosestOnSegment, InsideAtEitherEndAndDegenerate) {
  const Vec2 a(0, 0), b(10, 0);
  EXPECT_LT(dist(closest_on_segment(Vec2(4, 3), a, b), Vec2(4, 0)), 1e-12);
  EXPECT_LT(dist(closest_on_segment(Vec2(-2, 1), a, b), a), 1e-12);
  EXPECT_LT(dist(closest_on_segment(Vec2(15, -1), a, b), b), 1e-12);
  EXPECT_LT(dist(closest_on_segment(Vec2(3, 3), a, a), a), 1e-12);
}

}  // namespace
}  // namespace parallax::geom
