#include "level_set/transfer.hpp"

#include "mesh/triangle_locator.hpp"

#include <curvesmooth/errors.hpp>

#include <cmath>

namespace curvesmooth {

std::vector<double> transfer_p1(const FlatMesh& old_mesh, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points) {
  const TriangleLocator locator(old_mesh);
  std::vector<double> values(points.size());
  const long count = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < count; ++i) values[i] = locator.interpolate(points[i], old_values);
  for (double v : values)
    if (!std::isfinite(v)) throw SolverError("transfer: a new vertex lies outside the old mesh");
  return values;
}

}  // namespace curvesmooth
