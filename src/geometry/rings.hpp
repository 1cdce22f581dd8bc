#pragma once
#include "geometry/polyline.hpp"

#include <curvesmooth/geometry.hpp>

#include <vector>

namespace curvesmooth {

/// Twice the signed area (shoelace) of a closed polyline.
double twice_signed_area(const Polyline& ring);

/// Even-odd point-in-ring test (a point on the ring may go either way).
bool point_in_ring(Vec2 p, const Polyline& ring);

/// Turns rings with the house orientation (outer positive area, holes negative) into Contours:
/// hole flag from the sign of the area, parent = innermost ring that contains the ring.
/// Coordinates are multiplied by `scale` (normalized -> pixels).
std::vector<Contour> nest_rings(const std::vector<Polyline>& rings, double scale);

}  // namespace curvesmooth
