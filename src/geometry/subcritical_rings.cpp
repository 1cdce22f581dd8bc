#include "geometry/subcritical_rings.hpp"

#include "geometry/rings.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

bool is_subcritical(const Polyline& ring, double width, double height, double critical_radius,
                    const SubcriticalRule& rule) {
  const double disk = M_PI * critical_radius * critical_radius;
  const double tolerance = rule.border_tolerance * std::max(width, height);
  const bool on_border = std::any_of(ring.begin(), ring.end(), [&](const Vec2& p) {
    return p.x <= tolerance || p.y <= tolerance || p.x >= width - tolerance || p.y >= height - tolerance;
  });
  const double area = std::abs(0.5 * twice_signed_area(ring));
  if (!on_border) return area < disk;
  // Along a side perimeter is free: in the rectangle a set of at most half its area has perimeter at least
  // min(sqrt(pi A), the shorter side), a quarter disk at a corner or a strip across the image (docs/SPEC.md,
  // "Isolated specks").
  if (2.0 * area > width * height) return false;
  return area < std::min(rule.border_share * disk, 0.5 * critical_radius * std::min(width, height));
}

void drop_subcritical_rings(std::vector<Contour>& contours, cv::Mat& mask, double critical_radius_px,
                            const SubcriticalRule& rule) {
  drop_subcritical_rings(contours, mask, [=](const Ring&) { return critical_radius_px; }, rule);
}

void drop_subcritical_rings(std::vector<Contour>& contours, cv::Mat& mask,
                            const std::function<double(const Ring&)>& critical_radius_px, const SubcriticalRule& rule) {
  const double w = mask.cols, h = mask.rows;
  const int count = static_cast<int>(contours.size());
  std::vector<char> doomed(count, 0);
  for (int i = 0; i < count; ++i) {
    doomed[i] = is_subcritical(to_polyline(contours[i].points), w, h, critical_radius_px(contours[i].points), rule);
  }
  // A ring inside a removed one goes too (it is smaller still); only the outermost removed ring
  // needs its pixels changed, since everything inside it takes its outside's value.
  auto removed_ancestor = [&](int i) {
    for (int p = contours[i].parent; p >= 0; p = contours[p].parent)
      if (doomed[p]) return true;
    return false;
  };
  std::vector<char> remove(count, 0);
  for (int i = 0; i < count; ++i) remove[i] = doomed[i] || removed_ancestor(i);
  for (int i = 0; i < count; ++i) {
    if (!doomed[i] || removed_ancestor(i)) continue;
    Polyline ring;
    double x0 = w, y0 = h, x1 = 0, y1 = 0;
    for (const Point2& p : contours[i].points) {
      ring.push_back({p.x, p.y});
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    const unsigned char outside = contours[i].hole ? 255 : 0;
    for (int r = std::max(0, static_cast<int>(y0)); r <= std::min(mask.rows - 1, static_cast<int>(y1)); ++r)
      for (int c = std::max(0, static_cast<int>(x0)); c <= std::min(mask.cols - 1, static_cast<int>(x1)); ++c)
        if (point_in_ring({c + 0.5, r + 0.5}, ring)) mask.at<unsigned char>(r, c) = outside;
  }
  std::vector<int> new_index(count, -1);
  std::vector<Contour> kept;
  for (int i = 0; i < count; ++i)
    if (!remove[i]) new_index[i] = static_cast<int>(kept.size()), kept.push_back(std::move(contours[i]));
  for (Contour& c : kept)
    if (c.parent >= 0) c.parent = new_index[c.parent];
  contours = std::move(kept);
}

}  // namespace curvesmooth
