#pragma once
#include <algorithm>

namespace curvesmooth {

/// v (a position in cells or pixels) as an index in [0, count): the floor, clamped as a double before the
/// conversion, so that a position far outside, infinite or NaN (from extreme coordinates) is a side cell (NaN: 0),
/// never an undefined conversion. \pre count >= 1.
inline int clamped_cell(double v, int count) { return v >= 1.0 ? static_cast<int>(std::min(v, count - 1.0)) : 0; }

}  // namespace curvesmooth
