#include "render/raster_only_holes.hpp"

#include "front/pixel_components.hpp"
#include "geometry/polyline.hpp"
#include "geometry/rings.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  bool holds(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

}  // namespace

int fill_raster_only_holes(cv::Mat& mask, const std::vector<Contour>& contours,
                           const std::function<double(double x, double y)>& critical_radius_px) {
  const PixelComponents parts = pixel_components(mask == 0, 4);
  const cv::Mat& labels = parts.labels;
  const int count = parts.count();
  std::vector<int> first(count, -1);  // first pixel (row-major index) of each enclosed region below its disk
  int candidates = 0;
  for (int label = 1; label < count; ++label) {
    const cv::Rect& box = parts.components[label].box;
    const int x = box.x, y = box.y, w = box.width, h = box.height;
    if (x == 0 || y == 0 || x + w == mask.cols || y + h == mask.rows) continue;  // open to the border
    first[label] = -2;
    ++candidates;
  }
  if (candidates == 0) return 0;
  // A region's first pixel in row-major order is in its box's top row: read there only.
  for (int label = 1; label < count; ++label) {
    if (first[label] != -2) continue;
    const cv::Rect& box = parts.components[label].box;
    const int* row = labels.ptr<int>(box.y);
    for (int c = box.x; c < box.x + box.width && first[label] == -2; ++c)
      if (row[c] == label) first[label] = box.y * labels.cols + c;
  }
  std::vector<Polyline> rings;
  std::vector<Box> boxes;
  for (const Contour& contour : contours) {
    rings.push_back(to_polyline(contour.points));
    Box box;
    for (const Vec2& p : rings.back())
      box.x0 = std::min(box.x0, p.x), box.y0 = std::min(box.y0, p.y), box.x1 = std::max(box.x1, p.x),
      box.y1 = std::max(box.y1, p.y);
    boxes.push_back(box);
  }
  std::vector<bool> fill(count, false);
  int filled = 0;
  for (int label = 1; label < count; ++label) {
    if (first[label] < 0) continue;
    const Vec2 centre{first[label] % labels.cols + 0.5, first[label] / labels.cols + 0.5};
    const double radius = critical_radius_px(centre.x, centre.y);
    if (parts.components[label].area >= kPi * radius * radius) continue;
    bool in_a_ring = false;
    for (std::size_t k = 0; k < rings.size() && !in_a_ring; ++k)
      in_a_ring = boxes[k].holds(centre) && point_in_ring(centre, rings[k]);
    if (!in_a_ring) fill[label] = true, ++filled;
  }
  if (filled == 0) return 0;
  for (int label = 1; label < count; ++label) {  // each filled region on its box (enclosed: small ones)
    if (!fill[label]) continue;
    const cv::Rect& box = parts.components[label].box;
    for (int r = box.y; r < box.y + box.height; ++r) {
      const int* row = labels.ptr<int>(r);
      unsigned char* out = mask.ptr<unsigned char>(r);
      for (int c = box.x; c < box.x + box.width; ++c)
        if (row[c] == label) out[c] = 255;
    }
  }
  return filled;
}

}  // namespace curvesmooth
