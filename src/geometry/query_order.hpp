#pragma once
#include "mesh/vec2.hpp"

#include <vector>

namespace curvesmooth {

/// An order to ask nearest-curve queries in (SegmentDistance's `nearest` hint): the points bucketed in square
/// cells of about 64 points each, the cells row by row with every other row reversed, so that consecutive points
/// lie in the same or a neighbouring cell. Mesh vertices come sorted by (x, y), where consecutive points are
/// the next x anywhere in y and the last answer bounds little (the 2048 px nucleus tile, 4 M vertices: the polish
/// 8.36 -> 6.48 s, the whole job 48.7 -> 46.3 s, for 0.05 s of sorting; BENCHMARKS.md, "Speed, session 13").
/// A counting sort: O(n), stable, so the order is a function of the points alone. Returns indices into points.
std::vector<int> query_order(const std::vector<Vec2>& points);

}  // namespace curvesmooth
