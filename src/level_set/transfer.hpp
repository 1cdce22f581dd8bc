#pragma once
#include "mesh/flat_mesh.hpp"
#include "mesh/triangle_locator.hpp"

#include <vector>

namespace curvesmooth {

/// P1 interpolation of per-vertex values of an old mesh at new points: each point is located in
/// the old mesh (TriangleLocator) and the three vertex values are blended barycentrically. Exact for
/// linear fields; a point at an old vertex gets that vertex's value up to round-off.
std::vector<double> transfer_p1(const FlatMesh& old_mesh, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points);
/// The same through a locator of the old mesh already built (one for both transfers of a remesh).
std::vector<double> transfer_p1(const TriangleLocator& old_mesh, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points);

/// Per-triangle values of an old mesh carried to a new mesh: each new triangle takes the value of the old
/// triangle that contains its centroid (piecewise-constant fields such as the solver's dual variable).
std::vector<Vec2> transfer_per_triangle(const FlatMesh& old_mesh, const std::vector<Vec2>& old_values,
                                        const FlatMesh& new_mesh);
std::vector<Vec2> transfer_per_triangle(const TriangleLocator& old_mesh, const std::vector<Vec2>& old_values,
                                        const FlatMesh& new_mesh);

}  // namespace curvesmooth
