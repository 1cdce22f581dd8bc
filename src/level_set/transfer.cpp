#include "level_set/transfer.hpp"

#include "mesh/triangle_locator.hpp"

#include <curvesmooth/errors.hpp>

#include <array>
#include <cmath>

namespace curvesmooth {

std::vector<double> transfer_p1(const FlatMesh& old_mesh, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points) {
  return transfer_p1(TriangleLocator(old_mesh), old_values, points);
}

std::vector<double> transfer_p1(const TriangleLocator& locator, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points) {
  std::vector<double> values(points.size());
  const long count = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < count; ++i) values[i] = locator.interpolate(points[i], old_values);
  for (double v : values)
    if (!std::isfinite(v)) throw SolverError("transfer: a new vertex lies outside the old mesh");
  return values;
}

std::vector<Vec2> transfer_per_triangle(const FlatMesh& old_mesh, const std::vector<Vec2>& old_values,
                                        const FlatMesh& new_mesh) {
  return transfer_per_triangle(TriangleLocator(old_mesh), old_values, new_mesh);
}

std::vector<Vec2> transfer_per_triangle(const TriangleLocator& locator, const std::vector<Vec2>& old_values,
                                        const FlatMesh& new_mesh) {
  std::vector<Vec2> values(new_mesh.triangle_count());
  const long count = new_mesh.triangle_count();
#pragma omp parallel for schedule(static)
  for (long t = 0; t < count; ++t) {
    const TriangleVertices& v = new_mesh.triangle[t];
    const Vec2 centroid = (new_mesh.point[v[0]] + new_mesh.point[v[1]] + new_mesh.point[v[2]]) / 3.0;
    std::array<double, 3> weight;
    const int old = locator.locate(centroid, weight);
    values[t] = old >= 0 ? old_values[old] : Vec2{0.0, 0.0};
  }
  return values;
}

}  // namespace curvesmooth
