#pragma once
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// P1 interpolation of per-vertex values of an old mesh at new points: each point is located in
/// the old mesh (TriangleLocator) and the three vertex values are blended barycentrically. Exact for
/// linear fields; a point at an old vertex gets that vertex's value up to round-off.
std::vector<double> transfer_p1(const FlatMesh& old_mesh, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points);

}  // namespace curvesmooth
