#pragma once
#include "geometry/cell_index.hpp"

#include <opencv2/core.hpp>

#include <algorithm>

namespace curvesmooth {

/// A value per pixel of the image (a lambda floor, a thickness), read at a point (normalized coordinates) from the
/// pixel that holds it, the nearest pixel for a point outside the image. The values may cover only a box of the
/// image (from `origin`, value's size), 0 elsewhere: a floor set on a few thin parts then holds no float for every
/// pixel through the whole solve (16 MB at 2048 px). Empty: no value anywhere (at() is 0).
struct PixelMap {
  cv::Mat value;     // CV_32FC1 over the box
  cv::Point origin;  // the image pixel at value's (0, 0)
  cv::Size image;    // the image's size; empty: value's own (the box is the whole image)
  double pixel = 0.0;

  bool empty() const { return value.empty(); }

  /// The box the values cover, in image pixels.
  cv::Rect box() const { return cv::Rect(origin, value.size()); }

  /// The largest value over `window` (image pixels), 0 where no value is held.
  double largest_in(const cv::Rect& window) const {
    const cv::Rect overlap = window & box();
    if (overlap.empty()) return 0.0;
    double largest = 0.0;
    cv::minMaxLoc(value(overlap - origin), nullptr, &largest);
    return std::max(largest, 0.0);
  }

  double at(double x, double y) const {
    if (value.empty()) return 0.0;
    const cv::Size size = image.empty() ? value.size() : image;
    // Clamped as doubles before the conversion: a point far outside (or not finite) reads the nearest side pixel.
    const int col = clamped_cell(x / pixel, size.width) - origin.x;
    const int row = clamped_cell(y / pixel, size.height) - origin.y;
    if (col < 0 || row < 0 || col >= value.cols || row >= value.rows) return 0.0;
    return value.at<float>(row, col);
  }
};

}  // namespace curvesmooth
