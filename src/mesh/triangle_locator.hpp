#pragma once
#include "mesh/flat_mesh.hpp"

#include <array>
#include <vector>

namespace curvesmooth {

/// Point location on a FlatMesh through a uniform grid of buckets (each triangle listed in every
/// bucket its bounding box touches; about one triangle per bucket). Cheaper to build than a copy of
/// the CGAL triangulation, and a query scans only its bucket's triangles.
class TriangleLocator {
 public:
  explicit TriangleLocator(const FlatMesh& mesh);

  /// The triangle containing p and p's barycentric coordinates in it (counter-clockwise vertex
  /// order of mesh.triangle). A point a round-off outside every triangle of its bucket gets the
  /// triangle with the least negative coordinate, clamped. Returns -1 only outside the grid.
  int locate(Vec2 p, std::array<double, 3>& weight) const;

  /// P1 interpolation of per-vertex values at p.
  double interpolate(Vec2 p, const std::vector<double>& values) const;

 private:
  const FlatMesh& mesh_;
  int columns_ = 1, rows_ = 1;
  double cell_w_ = 1.0, cell_h_ = 1.0;
  std::vector<int> first_;     // per bucket: start in triangle_ (CSR), size buckets + 1
  std::vector<int> triangle_;  // triangles listed bucket by bucket
};

}  // namespace curvesmooth
