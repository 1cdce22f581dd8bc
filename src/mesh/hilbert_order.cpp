#include "mesh/hilbert_order.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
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

std::vector<std::size_t> hilbert_order(const std::vector<Vec2>& points, double width, double height) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) keyed[k] = {hilbert_index(points[k].x, points[k].y, width, height), k};
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    const Vec2 p = points[a.second], q = points[b.second];
    return std::tie(a.first, p.x, p.y) < std::tie(b.first, q.x, q.y);
  });
  std::vector<std::size_t> order(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace curvesmooth
