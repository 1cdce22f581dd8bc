#pragma once
#include "level_set/signed_distance.hpp"
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// Undoes the polish's shrinkage (issue 8). Besides removing wiggle, a heat flow of time t moves a curve
/// of curvature k by about k t inwards: 0.05 px on a 150 px circle at sigma 4 px, 0.27 px on a 30 px one.
/// Each ring of phi's zero level set is matched to the ring of `before` (the curve before the polish)
/// its points lie nearest to, and moved along its normal by the constant that gives it that ring's signed
/// area back: delta = (A_before - A_after) / L, with L its length off the image border (a side of the
/// image does not move). phi becomes the signed distance to its zero set, less delta within `band` of
/// the ring. A ring with no match, or one of several sharing a match (a split), keeps its place; no ring
/// moves by more than max_offset. Lengths in normalized units. Returns how many rings were moved.
int keep_ring_areas(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<Polyline>& before,
                    double width, double height, double band, double max_offset);

}  // namespace curvesmooth
