#pragma once
// The lambda the TV-L1 fidelity has at each point: the base lambda, raised towards corner tips (issue 6) and up to
// the floor that keeps thin parts (issue 14; docs/SPEC.md section 2).
#include "corners/corners.hpp"
#include "front/pixel_map.hpp"
#include "geometry/polyline.hpp"
#include "mesh/vec2.hpp"

#include <vector>

namespace curvesmooth {

/// Per point (normalized): max(corner_lambda, the floor's value at the point); the base lambda with neither.
/// `corner_settings` is the model's (ModelSettings::corners), handed down by the caller.
std::vector<double> lambda_field(const std::vector<Vec2>& points, const std::vector<Corner>& corners, double lambda,
                                 double pixel, const PixelMap& floor, const CornerSettings& corner_settings = {});

/// The largest lambda_field on a ring's points: the lambda that sets the smallest area the ring may have
/// (geometry/subcritical_rings.hpp).
double largest_ring_lambda(const Polyline& ring, const std::vector<Corner>& corners, double lambda, double pixel,
                           const PixelMap& floor, const CornerSettings& corner_settings = {});

}  // namespace curvesmooth
