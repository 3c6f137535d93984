// Delaunay triangulation of a small point set (the sample ball positions of a formation) and
// piecewise-linear interpolation over it. Bowyer-Watson insertion from a super-triangle: a few
// hundred points at most, built once when a formation is loaded.
#pragma once

#include <array>
#include <type_traits>
#include <vector>

#include "geom/vec2.h"

namespace parallax::geom {

class Delaunay {
 public:
  using Triangle = std::array<int, 3>;  // indices into points(), counter-clockwise

  Delaunay() = default;
  // Points closer than 1e-6 m to one before them are left out (they would make zero-area
  // triangles); their indices appear in no triangle.
  explicit Delaunay(std::vector<Vec2> points);

  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }

  // Barycentric weights of `p` over three point indices: inside the convex hull those of the
  // triangle that contains p; outside it, those of the nearest point of the hull's boundary
  // (two non-zero weights on an edge, one at a corner). With fewer than three points not all on
  // a line: the nearest point of the segment between two of them, or the single point.
  struct Weights {
    std::array<int, 3> index{-1, -1, -1};
    std::array<double, 3> weight{0.0, 0.0, 0.0};
    // The weighted sum of value_of(i) over the located point indices (index 0 is set whenever
    // the triangulation has a point).
    template <class F>
    auto blend(F value_of) const {
      std::decay_t<decltype(value_of(index[0]))> sum = weight[0] * value_of(index[0]);
      for (std::size_t k = 1; k < 3; ++k)
        if (index[k] >= 0) sum += weight[k] * value_of(index[k]);
      return sum;
    }
  };
  Weights locate(const Vec2& p) const;

 private:
  std::vector<Vec2> points_;
  std::vector<Triangle> triangles_;
  std::vector<std::array<int, 2>> hull_edges_;  // edges used by one triangle only
};

}  // namespace parallax::geom
