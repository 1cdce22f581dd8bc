#include "solve/lambda_field.hpp"

#include <algorithm>

namespace curvesmooth {

std::vector<double> lambda_field(const std::vector<Vec2>& points, const std::vector<Corner>& corners, double lambda,
                                 double pixel, const PixelMap& floor, const CornerSettings& corner_settings) {
  std::vector<double> field = corners.empty() ? std::vector<double>(points.size(), lambda)
                                              : corner_lambda(points, corners, lambda, pixel, corner_settings);
  if (!floor.empty())
    for (std::size_t i = 0; i < points.size(); ++i) field[i] = std::max(field[i], floor.at(points[i].x, points[i].y));
  return field;
}

double largest_ring_lambda(const Polyline& ring, const std::vector<Corner>& corners, double lambda, double pixel,
                           const PixelMap& floor, const CornerSettings& corner_settings) {
  double largest = ring_lambda(ring, corners, lambda, pixel, corner_settings);
  if (!floor.empty())
    for (const Vec2& p : ring) largest = std::max(largest, floor.at(p.x, p.y));
  return largest;
}

}  // namespace curvesmooth
