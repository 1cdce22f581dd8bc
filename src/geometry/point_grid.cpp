#include "geometry/point_grid.hpp"

#include <cmath>

namespace curvesmooth {

PointGrid::PointGrid(const std::vector<Vec2>& points, double reach) : points_(points), reach_(reach) {
  if (!(reach_ > 0.0)) return;
  for (int i = 0; i < static_cast<int>(points_.size()); ++i)
    cells_[key(cell_of(points_[i].x), cell_of(points_[i].y))].push_back(i);
}

long PointGrid::cell_of(double v) const { return static_cast<long>(std::floor(v / reach_)); }

int PointGrid::nearest(Vec2 q, double* distance_out) const {
  int best = -1;
  double best_distance = reach_;
  if (reach_ > 0.0) {
    const long cx = cell_of(q.x), cy = cell_of(q.y);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto found = cells_.find(key(cx + dx, cy + dy));
        if (found == cells_.end()) continue;
        for (int i : found->second) {
          const double d = distance(q, points_[i]);
          if (d < best_distance || (d == best_distance && best >= 0 && i < best)) best = i, best_distance = d;
        }
      }
  }
  if (distance_out) *distance_out = best >= 0 ? best_distance : reach_;
  return best;
}

}  // namespace curvesmooth
