#include "corners/chord_turns.hpp"
#include "corners/corners.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace curvesmooth {

std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius) {
  std::vector<double> weight(points.size(), 1.0);
  if (centres.empty() || !(radius > 0.0)) return weight;
  // Centres by grid cell of side `radius`: only the 3 x 3 cells around a point can be within radius.
  auto cell_of = [&](double v) { return static_cast<long>(std::floor(v / radius)); };
  auto key = [](long cx, long cy) { return (cx << 32) ^ (cy & 0xffffffffL); };
  std::unordered_map<long, std::vector<Vec2>> cells;
  for (const Vec2& c : centres) cells[key(cell_of(c.x), cell_of(c.y))].push_back(c);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const long cx = cell_of(points[i].x), cy = cell_of(points[i].y);
    double nearest = radius;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto found = cells.find(key(cx + dx, cy + dy));
        if (found == cells.end()) continue;
        for (const Vec2& c : found->second) nearest = std::min(nearest, distance(points[i], c));
      }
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
