#pragma once
#include "level_set/signed_distance.hpp"
#include "mesh/flat_mesh.hpp"

#include <functional>
#include <vector>

namespace curvesmooth {

/// The critical radius (normalized) that applies to a ring of the zero level set (normalized
/// coordinates): 2 / lambda, with the largest lambda the ring sits in.
using RingCriticalRadius = std::function<double(const Polyline&)>;

/// Clears from phi the components and holes of its zero level set (`rings`, zero_contour of phi, which the
/// caller has anyway) that no TV-L1 minimizer can have
/// (area below pi r_c^2, a quarter of that on the border of [0, width] x [0, height]; the rule and
/// its proof are at geometry/subcritical_rings.hpp): the vertices inside each such ring take the sign
/// of its outside. For the polish (issue 8), which must start from the TV-L1 answer and cannot tell a
/// sub-pixel remnant from a small disk after it has shrunk both. Returns how many rings were cleared.
int clear_subcritical_regions(const FlatMesh& mesh, const std::vector<Polyline>& rings, std::vector<double>& phi,
                              double width, double height, const RingCriticalRadius& critical_radius);

}  // namespace curvesmooth
