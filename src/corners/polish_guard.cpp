#include "corners/chord_turns.hpp"
#include "corners/corners.hpp"
#include "geometry/point_grid.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius) {
  std::vector<double> weight(points.size(), 1.0);
  if (centres.empty() || !(radius > 0.0)) return weight;
  const PointGrid grid(centres, radius);
  for (std::size_t i = 0; i < points.size(); ++i) {
    double nearest = radius;
    grid.nearest(points[i], &nearest);
    const double ratio = nearest / radius;
    weight[i] = ratio * ratio;
  }
  return weight;
}

std::vector<Vec2> sharp_turn_points(const std::vector<Polyline>& rings, double pixel, double lambda,
                                    const CornerSettings& settings) {
  std::vector<Vec2> sharp;
  const ChordWindow w = chord_window(pixel, lambda, settings);
  for (const Polyline& ring : rings) {
    const std::vector<Vec2> p = resample_ring(ring, w.step);
    if (static_cast<int>(p.size()) < 2 * w.k + 1) continue;  // shorter than two windows: a blob, no ends
    const std::vector<double> turn = chord_turns(p, w.k);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(turn[i]) > w.threshold) sharp.push_back(p[i]);
  }
  return sharp;
}

}  // namespace curvesmooth
