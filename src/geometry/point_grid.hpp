#pragma once
#include "mesh/vec2.hpp"

#include <unordered_map>
#include <vector>

namespace curvesmooth {

/// Points bucketed in square cells of side `reach`: the nearest of them within `reach` of a query,
/// looking at the 3 x 3 cells around it only. Ties go to the point given first.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec2>& points, double reach);  // keeps a reference: points must outlive the grid
  PointGrid(std::vector<Vec2>&&, double) = delete;

  /// Index (into the constructor's points) of the nearest point within reach of q, or -1. Its distance
  /// is written to *distance_out when given.
  int nearest(Vec2 q, double* distance_out = nullptr) const;

 private:
  long cell_of(double v) const;
  static unsigned long key(long cx, long cy) {
    return (static_cast<unsigned long>(cx) << 32) ^ (static_cast<unsigned long>(cy) & 0xffffffffUL);
  }

  const std::vector<Vec2>& points_;
  double reach_;
  std::unordered_map<unsigned long, std::vector<int>> cells_;
};

}  // namespace curvesmooth
