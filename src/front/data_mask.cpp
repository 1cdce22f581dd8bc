#include "front/data_mask.hpp"

#include "critical_radius.hpp"
#include "front/row_strips.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace curvesmooth {

namespace {

// The data blur is at most a quarter of the radius: the whole image's, and on a thin part its own.
double sigma_cap_px(double radius_px) { return 0.25 * radius_px; }

}  // namespace

double data_sigma_applied(const Options& options, double radius_px) {
  if (options.model != Model::Polished || options.corners) return 0.0;
  return std::min(options.data_sigma_px, sigma_cap_px(radius_px));
}

cv::Mat data_mask(const cv::Mat& binary, double sigma_px) {
  if (!(sigma_px > 0.0)) return binary;
  // BORDER_REFLECT mirrors about the image's edge, so an edge that meets the border at a right angle
  // sees no border at all.
  return gaussian_threshold(binary, sigma_px, cv::BORDER_REFLECT);
}

cv::Mat data_mask(const cv::Mat& binary, double sigma_px, const PixelMap& lambda_px) {
  const cv::Mat global = data_mask(binary, sigma_px);
  if (lambda_px.empty() || !(sigma_px > 0.0)) return global;
  // sigma(x) = min(sigma, R(x) / 4) with R(x) = 2 / lambda(x), rounded down to a level of 1/8 px: one blur a level,
  // on the floor's box only (the floor is 0 outside it).
  constexpr double kLevel = 0.125;
  const int global_level = static_cast<int>(std::floor(sigma_px / kLevel));
  const auto level_at = [&](float lambda) {
    return lambda > 0.0f
               ? std::min(static_cast<int>(std::floor(sigma_cap_px(critical_radius_px(lambda, 1.0)) / kLevel)),
                          global_level)
               : -1;
  };
  const cv::Rect box = lambda_px.box();
  std::map<int, cv::Mat> blurred;  // level -> the mask at that scale, on the box
  cv::Mat out = global.clone();
  for (int y = 0; y < box.height; ++y) {
    const float* lambda = lambda_px.value.ptr<float>(y);
    for (int x = 0; x < box.width; ++x) {
      const int level = level_at(lambda[x]);
      if (level < 0 || level * kLevel >= sigma_px) continue;
      auto at = blurred.find(level);
      if (at == blurred.end()) {
        const double sigma = level * kLevel;
        at = blurred.emplace(level, sigma > 0.0 ? gaussian_threshold_in(binary, sigma, cv::BORDER_REFLECT, box)
                                                : cv::Mat(binary(box)))
                 .first;
      }
      out.at<std::uint8_t>(box.y + y, box.x + x) = at->second.at<std::uint8_t>(y, x) ? 255 : 0;
    }
  }
  return out;
}

namespace {

// {G_sigma * window > 1/2} on `inner` (window coordinates): the window's own blur, with `border` beyond its sides.
cv::Mat blurred_above_half(const cv::Mat& foreground_window, double sigma_px, int half, int border,
                           const cv::Rect& inner) {
  cv::Mat unit, blurred, above;
  foreground_window.convertTo(unit, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(unit, blurred, cv::Size(2 * half + 1, 2 * half + 1), sigma_px, sigma_px, border);
  cv::compare(blurred(inner), 0.5f, above, cv::CMP_GT);
  return above;
}

int kernel_half(double sigma_px) { return static_cast<int>(std::ceil(4.0 * sigma_px)); }

}  // namespace

cv::Mat gaussian_threshold_in(const cv::Mat& binary, double sigma_px, int border, const cv::Rect& box) {
  // As a tile of gaussian_threshold: within the box's window (grown by the kernel's reach), the same sums of the
  // same pixels as the whole image's blur, and at the image's sides the same border.
  const int half = kernel_half(sigma_px);
  const cv::Rect window =
      cv::Rect(box.x - half, box.y - half, box.width + 2 * half, box.height + 2 * half) & cv::Rect(0, 0, binary.cols, binary.rows);
  cv::Mat foreground;
  cv::compare(binary(window), 0, foreground, cv::CMP_NE);
  return blurred_above_half(foreground, sigma_px, half, border, box - window.tl());
}

cv::Mat gaussian_threshold(const cv::Mat& binary, double sigma_px, int border) {
  const cv::Mat foreground = non_zero_mask(binary);
  const int half = kernel_half(sigma_px);
  // Tile by tile. Where a tile's window (the tile grown by the kernel's reach) is all foreground or all background,
  // the blur there is that value and the threshold gives the mask back; a constant border of 0 beyond a side
  // makes a window reaching past it mixed. Elsewhere the window is blurred on its own: the same sums of the same
  // pixels as a blur of the whole image, and at the image's sides the same border, so the same bits (checked
  // against the whole image's blur in tests/data_mask_test.cpp), without a float copy of the image. Tiles are at
  // least 8 reaches wide, and when the mixed tiles' windows add up to half the image or more, the image goes by
  // full-width strips of at least 32 reaches instead (their windows overlap less). Tiles and strips are
  // independent, so they run in parallel (OpenMP's threads; in a parallel region, on its thread).
  const cv::Rect image(0, 0, binary.cols, binary.rows);
  const int side = std::max(64, 8 * half);
  const int tiles_across = (binary.cols + side - 1) / side, tiles_down = (binary.rows + side - 1) / side;
  // Each tile's window counted on the team (a whole-image read), then the mixed ones listed in tile order.
  std::vector<std::uint8_t> is_mixed(static_cast<std::size_t>(tiles_across) * tiles_down);
  const auto tile_at = [&](int k) { return cv::Rect((k % tiles_across) * side, (k / tiles_across) * side, side, side) & image; };
  const auto reach_of = [&](const cv::Rect& tile) {
    return cv::Rect(tile.x - half, tile.y - half, tile.width + 2 * half, tile.height + 2 * half);
  };
  for_row_strips(tiles_down, static_cast<long>(tiles_across) * side * side, [&](int first_row, int last_row) {
    for (int k = first_row * tiles_across; k < last_row * tiles_across; ++k) {
      const cv::Rect reach = reach_of(tile_at(k)), window = reach & image;
      const int count = cv::countNonZero(foreground(window));
      const bool zeros_beyond = border == cv::BORDER_CONSTANT && window != reach;
      is_mixed[k] = !(count == 0 || (count == window.area() && !zeros_beyond));
    }
  });
  std::vector<std::pair<cv::Rect, cv::Rect>> mixed;  // (tile, window)
  long mixed_area = 0;
  for (int k = 0; k < static_cast<int>(is_mixed.size()); ++k) {
    if (!is_mixed[k]) continue;
    const cv::Rect tile = tile_at(k), window = reach_of(tile) & image;
    mixed.push_back({tile, window});
    mixed_area += window.area();
  }
  cv::Mat out;
  if (2 * mixed_area >= image.area()) {
    mixed.clear();
    const int rows = std::max(128, 32 * half);
    for (int y = 0; y < binary.rows; y += rows) {
      const cv::Rect strip = cv::Rect(0, y, binary.cols, rows) & image;
      mixed.push_back({strip, cv::Rect(0, strip.y - half, binary.cols, strip.height + 2 * half) & image});
    }
    out.create(binary.size(), CV_8UC1);
  } else {
    out = copy_of(foreground);
  }
  const int count = static_cast<int>(mixed.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < count; ++k) {
    const auto& [tile, window] = mixed[k];
    blurred_above_half(foreground(window), sigma_px, half, border,
                       cv::Rect(tile.x - window.x, tile.y - window.y, tile.width, tile.height))
        .copyTo(out(tile));
  }
  return out;
}

}  // namespace curvesmooth
