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
  // The 4-connected regions of the background as runs (no label image), each with its box and area; a region whose
  // box reaches the border is open to it, not a hole.
  const RunComponents regions = run_components(mask, 4, RunPixels::Zero);
  const ComponentRuns grouped = component_runs(regions);
  const int count = regions.count;
  const auto open = [&](int c) {
    const cv::Rect& box = grouped.box[c];
    return box.x == 0 || box.y == 0 || box.x + box.width == mask.cols || box.y + box.height == mask.rows;
  };
  int candidates = 0;
  for (int c = 0; c < count; ++c) candidates += !open(c);
  if (candidates == 0) return 0;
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
  std::vector<char> fill(count, 0);
  int filled = 0;
  for (int c = 0; c < count; ++c) {
    if (open(c)) continue;
    const RunComponents::Run& first = regions.runs[grouped.order[grouped.begin[c]]];  // its first pixel: row-major
    const Vec2 centre{first.x0 + 0.5, first.y + 0.5};
    const double radius = critical_radius_px(centre.x, centre.y);
    if (grouped.area[c] >= kPi * radius * radius) continue;
    bool in_a_ring = false;
    for (std::size_t k = 0; k < rings.size() && !in_a_ring; ++k)
      in_a_ring = boxes[k].holds(centre) && point_in_ring(centre, rings[k]);
    if (!in_a_ring) fill[c] = 1, ++filled;
  }
  if (filled == 0) return 0;
  for (std::size_t k = 0; k < regions.runs.size(); ++k)
    if (fill[regions.component[k]]) regions.runs[k].fill(mask, 255);
  return filled;
}

}  // namespace curvesmooth
