#pragma once
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace curvesmooth {

/// A value per pixel of the image (a lambda floor, a thickness), read at a point (normalized coordinates) from the
/// pixel that holds it. Empty: no value anywhere (at() is 0).
struct PixelMap {
  cv::Mat value;  // CV_32FC1, rows x cols of the image
  double pixel = 0.0;

  bool empty() const { return value.empty(); }

  double at(double x, double y) const {
    if (value.empty()) return 0.0;
    const int col = std::clamp(static_cast<int>(std::floor(x / pixel)), 0, value.cols - 1);
    const int row = std::clamp(static_cast<int>(std::floor(y / pixel)), 0, value.rows - 1);
    return value.at<float>(row, col);
  }
};

}  // namespace curvesmooth
