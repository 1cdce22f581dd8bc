#pragma once
#include "level_set/signed_distance.hpp"

#include <vector>

namespace curvesmooth::synthetic {

/// Outline of the union of simple polygons (pixel units, any orientation, closed: back() -> front() implied),
/// through Boost.Geometry. Returns the outer rings and the holes of the union; read them by the even-odd rule.
std::vector<Polyline> union_outline(const std::vector<Polyline>& pieces);

}  // namespace curvesmooth::synthetic
