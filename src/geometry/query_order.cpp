#include "geometry/query_order.hpp"

#include "bucket_table.hpp"
#include "geometry/cell_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

std::vector<int> query_order(const std::vector<Vec2>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> order(n);
  if (n == 0) return order;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double min_x = kInfinity, max_x = -kInfinity, min_y = kInfinity, max_y = -kInfinity;  // of the finite points
  for (const Vec2& p : points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y))) continue;
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  // About 64 points a cell on average, at most 4096 cells a side (the counts stay small beside the points).
  constexpr double kPointsPerCell = 64.0;
  constexpr int kMaxCellsPerSide = 4096;
  const double extent = std::max(max_x - min_x, max_y - min_y);
  const double cell = extent > 0.0 ? std::max(std::sqrt((max_x - min_x) * (max_y - min_y) * kPointsPerCell / n),
                                              extent / kMaxCellsPerSide)
                                   : 1.0;
  // Cells clamped as doubles before the cast (a NaN, from an infinite extent, goes to cell 0).
  const int columns = clamped_cell((max_x - min_x) / cell, kMaxCellsPerSide) + 1;
  const int rows = clamped_cell((max_y - min_y) / cell, kMaxCellsPerSide) + 1;
  std::vector<int> bucket(n);
#pragma omp parallel for schedule(static) if (n > (1 << 15))
  for (int i = 0; i < n; ++i) {
    const Vec2 p = points[i];
    const int row = std::isfinite(p.y) ? clamped_cell((p.y - min_y) / cell, rows) : 0;
    const int column = std::isfinite(p.x) ? clamped_cell((p.x - min_x) / cell, columns) : 0;
    bucket[i] = row * columns + (row % 2 == 0 ? column : columns - 1 - column);  // every other row reversed
  }
  return bucket_table<int>(rows * columns, n, [&](int i, auto&& add) { add(bucket[i], i); }).entries;
}

}  // namespace curvesmooth
