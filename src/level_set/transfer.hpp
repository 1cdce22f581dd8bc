#pragma once
#include "mesh/cgal_types.hpp"
#include "mesh/vec2.hpp"

#include <vector>

namespace curvesmooth {

/// P1 interpolation of per-vertex values of an old triangulation (indexed by its info().index)
/// at new points: locate each point in the old triangulation (walking from the last face found,
/// so nearby points cost little) and blend the three vertex values barycentrically. Exact for
/// linear fields; a point at an old vertex gets that vertex's value.
std::vector<double> transfer_p1(const Delaunay& old_triangulation, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points);

}  // namespace curvesmooth
