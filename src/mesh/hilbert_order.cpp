#include "mesh/hilbert_order.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace curvesmooth {

namespace {

constexpr int kOrder = 24;  // cells per side 2^24: 1/8192 px at 2048 px, far below the finest mesh size

std::uint32_t cell(double value, double side) {
  const double scaled = std::floor(value / side * static_cast<double>(1u << kOrder));
  return static_cast<std::uint32_t>(std::clamp(scaled, 0.0, static_cast<double>((1u << kOrder) - 1)));
}

}  // namespace

std::uint64_t hilbert_index(double x, double y, double width, double height) {
  std::uint32_t cx = cell(x, width), cy = cell(y, height);
  std::uint64_t index = 0;
  const std::uint32_t last = (1u << kOrder) - 1;
  for (std::uint32_t s = 1u << (kOrder - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (cx & s) ? 1 : 0, ry = (cy & s) ? 1 : 0;
    index += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // turn the quadrant so that the curve's pieces join end to end
      if (rx == 1) cx = last - cx, cy = last - cy;
      std::swap(cx, cy);
    }
  }
  return index;
}

}  // namespace curvesmooth
