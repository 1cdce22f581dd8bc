#pragma once
#include "level_set/signed_distance.hpp"

#include <vector>

namespace curvesmooth {

/// The closed ring resampled at arc-length spacing about `step` (the last sample is not repeated);
/// empty when the ring is shorter than 3 steps.
std::vector<Vec2> resample_ring(const Polyline& ring, double step);

/// Per sample i of a closed, evenly resampled ring: the signed turn (radians, > 0 to the left) from
/// the chord p[i-k] -> p[i] to the chord p[i] -> p[i+k].
std::vector<double> chord_turns(const std::vector<Vec2>& p, int k);

}  // namespace curvesmooth
