#pragma once
#include "level_set/signed_distance.hpp"
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// Undoes the polish's shrinkage (issue 8). Besides removing wiggle, a heat flow of time t moves a curve
/// of curvature k by about k t inwards: 0.05 px on a 150 px circle at sigma 4 px, 0.27 px on a 30 px one.
/// Each ring of phi's zero level set is matched to the ring of `before` (the curve before the polish)
/// its points lie nearest to, and moved along its normal by w delta, where w is the polish's guard weight
/// (min(1, (distance to the nearest of `held` / held_radius)^2), 1 everywhere when `held` is empty: where
/// the flow was held off the curve did not move, so it is not moved back) and delta gives the ring that
/// ring's signed area back: delta = (A_before - A_after) / (integral of w along the ring off the image
/// border; a side of the image does not move). phi becomes the signed distance to its zero set, less
/// w delta within `band` of the ring. A ring keeps its place when it has no match, when the match is
/// one-to-many (a split) or many-to-one (a merge), or when the two areas differ in sign; delta is at most
/// max_offset < band. Lengths in normalized units. Returns how many rings were moved.
int keep_ring_areas(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<Polyline>& before,
                    double width, double height, double band, double max_offset,
                    const std::vector<Vec2>& held = {}, double held_radius = 0.0);

}  // namespace curvesmooth
