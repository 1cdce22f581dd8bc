#pragma once
#include <curvesmooth/geometry.hpp>

#include <vector>

namespace curvesmooth {

/// Fewer vertices, same topology, for a set of closed rings that may share edges (the labels of a partition):
/// CGAL's Polyline_simplification_2 on one constrained triangulation of all the rings, removing a vertex only
/// while every original vertex it stood for lies within `tolerance_px` of the new edge and no edge of any ring
/// is crossed. A stretch two rings share (the same points) is one constraint in the triangulation, so it is
/// simplified once and stays shared, bit for bit. Rings keep at least 3 points and their orientation.
/// \pre the rings do not cross (they may touch and share edges); tolerance_px > 0.
std::vector<Ring> simplify_rings(const std::vector<Ring>& rings, double tolerance_px);

}  // namespace curvesmooth
