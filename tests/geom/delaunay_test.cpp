#include "geom/delaunay.h"

#include <gtest/gtest.h>

#include <random>

#include "geom/polygon.h"

namespace parallax::geom {
namespace {

double tri_area(const Delaunay& d, const Delaunay::Triangle& t) {
  const auto& p = d.points();
  return cross(p[static_cast<std::size_t>(t[1])] - p[static_cast<std::size_t>(t[0])],
               p[static_cast<std::size_t>(t[2])] - p[static_cast<std::size_t>(t[0])]) / 2.0;
}

// A triangulation covers the hull exactly once (areas add up to the hull's, every triangle
// counter-clockwise) and is Delaunay (no point strictly inside a triangle's circumcircle).
void expect_valid(const Delaunay& d) {
  double sum = 0.0;
  for (const auto& t : d.triangles()) {
    const double a = tri_area(d, t);
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_NEAR(sum, ConvexPolygon::hull(d.points()).area(), 1e-6 * (1.0 + sum));
  for (const auto& t : d.triangles()) {
    const auto& p = d.points();
    const Vec2 a = p[static_cast<std::size_t>(t[0])], b = p[static_cast<std::size_t>(t[1])], c = p[static_cast<std::size_t>(t[2])];
    // Circumcentre.
    const double dd = 2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
    const Vec2 o((a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) + c.squaredNorm() * (a.y() - b.y())) / dd,
                 (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) + c.squaredNorm() * (b.x() - a.x())) / dd);
    const double r = (a - o).norm();
    for (const Vec2& q : p) EXPECT_GE((q - o).norm(), r - 1e-6 * (1.0 + r));
  }
}

TEST(Delaunay, RandomPointsMakeAValidTriangulation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-54.5, 54.5), uy(-36.0, 36.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 60; ++i) pts.emplace_back(ux(rng), uy(rng));
    const Delaunay d(pts);
    EXPECT_GE(d.triangles().size(), 60u);  // 2n - 2 - hull points
    expect_valid(d);
  }
}

TEST(Delaunay, RegularGridWithCocircularPointsIsCoveredOnce) {
  std::vector<Vec2> pts;
  for (double x = -54.5; x <= 54.6; x += 10.9)
    for (double y = -36.0; y <= 36.1; y += 12.0) pts.emplace_back(x, y);
  const Delaunay d(pts);
  expect_valid(d);
  EXPECT_EQ(d.triangles().size(), 2u * 10u * 6u);
}

// The point the weights stand for.
Vec2 point_at(const Delaunay& d, const Delaunay::Weights& w) {
  return w.blend([&](int j) { return d.points()[static_cast<std::size_t>(j)]; });
}

TEST(Delaunay, WeightsReproduceLinearFunctionsAndClampOutsideTheHull) {
  const Delaunay d({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 6}});
  const auto f = [](const Vec2& p) { return 3.0 * p.x() - 2.0 * p.y() + 1.0; };
  for (const Vec2& q : {Vec2(1, 1), Vec2(9, 2), Vec2(5, 5), Vec2(4, 6), Vec2(0, 7)}) {
    const auto w = d.locate(q);
    EXPECT_NEAR(w.blend([](int) { return 1.0; }), 1.0, 1e-9);
    EXPECT_NEAR(w.blend([&](int j) { return f(d.points()[static_cast<std::size_t>(j)]); }), f(q), 1e-9) << q.transpose();
  }
  // Outside: the nearest boundary point, (10, 3) for (14, 3).
  const Vec2 at = point_at(d, d.locate({14, 3}));
  EXPECT_NEAR((at - Vec2(10, 3)).norm(), 0.0, 1e-9);
}

TEST(Delaunay, FewOrCollinearPointsInterpolateAlongTheLine) {
  const Delaunay one({{1, 1}});
  EXPECT_EQ(one.locate({5, 5}).index[0], 0);
  const Delaunay line({{0, 0}, {10, 0}, {5, 0}});
  EXPECT_TRUE(line.triangles().empty());
  const Vec2 at = point_at(line, line.locate({7, 3}));
  EXPECT_NEAR((at - Vec2(7, 0)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace parallax::geom
