#pragma once
#include "level_set/signed_distance.hpp"

#include <vector>

namespace curvesmooth::baselines {

/// Distances between two sets of closed curves, in the curves' own units.
struct CurveDistance {
  double mean = 0.0;       // (mean over A of d(a, B) + mean over B of d(b, A)) / 2, by arc length
  double hausdorff = 0.0;  // max of the two directed maxima (over the samples)
};

/// Points every `spacing` (or closer) along closed polylines, vertices included.
std::vector<Vec2> sample_curves(const std::vector<Polyline>& curves, double spacing);

/// Symmetric boundary distance between curve sets a and b, sampling each every `spacing`.
/// Empty against non-empty is +infinity; both empty is 0.
CurveDistance curve_distance(const std::vector<Polyline>& a, const std::vector<Polyline>& b, double spacing);

}  // namespace curvesmooth::baselines
