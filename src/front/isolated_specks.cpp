#include "front/isolated_specks.hpp"

#include "front/inscribed_radius.hpp"
#include "front/pixel_components.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace curvesmooth {

namespace {

// Whether component K (8-connected, of `inside`) is cleared by the rule of clear_isolated_specks.
bool is_isolated_speck(const cv::Mat& inside, const RunComponents& components, const ComponentRuns& grouped, int k,
                       double radius_px, const PixelMap& lambda_floor_px) {
  const cv::Rect& box = grouped.box[k];
  const long area = grouped.area[k];
  // Nothing at or above the critical disk of the base lambda can qualify (a floor only lowers the bound).
  if (!(area < M_PI * radius_px * radius_px)) return false;
  const cv::Rect image(0, 0, inside.cols, inside.rows);
  const int grow = static_cast<int>(std::ceil(2.0 * radius_px)) + 2;
  const cv::Rect window = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & image;
  // What a minimizer could hold here lies within R of K: if that can be more than half the image, the
  // isoperimetric bounds below do not hold (the whole image has no perimeter at all).
  const int reach = static_cast<int>(std::ceil(radius_px)) + 1;
  const cv::Rect grown(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach);
  const cv::Rect near = grown & image;
  if (2.0 * near.area() > static_cast<double>(image.area())) return false;
  // The critical radius: 2 / the largest lambda (pixel units) near K.
  const double lambda_px = std::max(2.0 / radius_px, lambda_floor_px.largest_in(window));
  const double critical = 2.0 / lambda_px;
  // Near a side perimeter along it is free. In a rectangle a set of at most half its area has perimeter at least
  // min(sqrt(pi A), the shorter side) (a quarter disk at a corner, or a strip across the image), so a kept part
  // pays off only if lambda |C ∩ K| exceeds that: never when |K| < min(pi c^2 / 4, c h / 2), c = 2 / lambda.
  const bool near_border = near != grown;
  const double shorter_side = std::min(inside.cols, inside.rows);
  const double bound = near_border ? std::min(0.25 * M_PI * critical * critical, 0.5 * critical * shorter_side)
                                   : M_PI * critical * critical;
  if (!(area < bound)) return false;
  // Isolation: the distance from every other component's pixel centre to K's nearest one, less sqrt 2 (two unit
  // squares are at least their centres' distance less sqrt 2 apart), exceeds 2 R. Farther pixels are outside the
  // window. The other components' pixels are those of `inside` that are not K's.
  // The exact squared distance to K at the nearest such pixel, in integers (on one thread: OpenCV's transform
  // spread each small window over its pool, which made two threads slower than one).
  const cv::Mat not_k = ~grouped.mask(components, k, window);
  const long nearest = smallest_squared_distance(not_k, inside(window) & not_k);
  // Rounded to float, as OpenCV's precise transform gave it (the rule's decisions unchanged at its boundary).
  return nearest < 0 || double(float(std::sqrt(double(nearest)))) - std::sqrt(2.0) > 2.0 * radius_px;
}

// Clears (sets to `fill`) the isolated sub-critical components of `inside` (255 / 0); with `skip_border`, those
// that touch the image's border are never cleared (the background around the objects). Returns how many.
int clear_components(const cv::Mat& inside, cv::Mat& mask, std::uint8_t fill, bool skip_border, double radius_px,
                     const PixelMap& lambda_floor_px) {
  const RunComponents components = run_components(inside, 8);
  const ComponentRuns grouped = component_runs(components);
  int cleared = 0;
  for (int k = 0; k < components.count; ++k) {
    const cv::Rect& box = grouped.box[k];
    if (skip_border && (box.x == 0 || box.y == 0 || box.x + box.width == mask.cols || box.y + box.height == mask.rows))
      continue;
    if (!is_isolated_speck(inside, components, grouped, k, radius_px, lambda_floor_px)) continue;
    for (int e = grouped.begin[k]; e < grouped.begin[k + 1]; ++e) components.runs[grouped.order[e]].fill(mask, fill);
    ++cleared;
  }
  return cleared;
}

}  // namespace

ClearedSpecks clear_isolated_specks(cv::Mat& mask, double radius_px, const PixelMap& lambda_floor_px) {
  ClearedSpecks cleared;
  // Holes first, then the components of the mask with those holes filled: each pass certifies on the data it
  // changes, so the minimizers stay the same sets through both.
  const cv::Mat background = mask == 0;
  cleared.holes = clear_components(background, mask, 255, true, radius_px, lambda_floor_px);
  const cv::Mat foreground = mask != 0;
  cleared.components = clear_components(foreground, mask, 0, false, radius_px, lambda_floor_px);
  return cleared;
}

}  // namespace curvesmooth
