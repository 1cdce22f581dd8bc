#include "corners/corners.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

namespace {
double distance_to_tips(Vec2 p, const std::vector<Corner>& corners) {
  double d = std::numeric_limits<double>::infinity();
  for (const Corner& c : corners) d = std::min(d, distance(p, c.tip));
  return d;
}
}  // namespace

std::vector<double> corner_lambda(const std::vector<Vec2>& points, const std::vector<Corner>& corners, double lambda,
                                  double pixel, const CornerSettings& settings) {
  std::vector<double> field(points.size(), settings.elsewhere * lambda);
  const double floor = settings.tip_floor_px * pixel;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = distance_to_tips(points[i], corners);
    field[i] = std::max(field[i], settings.strength / std::max(d, floor));
  }
  return field;
}

double ring_lambda(const Polyline& ring, const std::vector<Corner>& corners, double lambda, double pixel,
                   const CornerSettings& settings) {
  if (corners.empty()) return lambda;
  double largest = 0.0;
  for (const double l : corner_lambda(ring, corners, lambda, pixel, settings)) largest = std::max(largest, l);
  return largest;
}

int halve_sizes_near_corners(const std::vector<Vec2>& points, std::vector<double>& size,
                             const std::vector<Corner>& corners, double lambda, double pixel, double min_size,
                             const CornerSettings& settings) {
  const double radius = std::max(settings.refine_min_px * pixel, settings.refine_radius / lambda);
  int changed = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (distance_to_tips(points[i], corners) >= radius) continue;
    const double halved = std::max(0.5 * size[i], min_size);
    if (halved < size[i]) size[i] = halved, ++changed;
  }
  return changed;
}

}  // namespace curvesmooth
