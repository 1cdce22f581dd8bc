#include <curvesmooth/errors.hpp>
#include <curvesmooth/render.hpp>

#include "front/mask_boundary.hpp"
#include "front/foreground.hpp"
#include "geometry/rings.hpp"
#include "geometry/polyline.hpp"

#include <string>

namespace curvesmooth {

std::vector<Contour> mask_contours(const cv::Mat& mask) {
  return nest_rings(mask_boundary(foreground(mask)), 1.0);
}

cv::Mat rasterize(const std::vector<Contour>& contours, cv::Size size) {
  if (size.width <= 0 || size.height <= 0)
    throw InvalidInput("raster size must be positive, got " + std::to_string(size.width) + " x " +
                       std::to_string(size.height));
  std::vector<Polyline> rings;
  rings.reserve(contours.size());
  for (const Contour& contour : contours) {
    if (contour.points.size() < 2) continue;
    rings.push_back(to_polyline(contour.points));
  }
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  if (rings.empty()) return mask;
  const EvenOddRule rule(rings);
  for (int r = 0; r < size.height; ++r) {
    unsigned char* row = mask.ptr<unsigned char>(r);
    for (int c = 0; c < size.width; ++c)
      if (rule.inside({c + 0.5, r + 0.5})) row[c] = 255;
  }
  return mask;
}

}  // namespace curvesmooth
