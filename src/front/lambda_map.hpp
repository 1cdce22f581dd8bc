#pragma once
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace curvesmooth {

/// A floor on lambda per pixel of the image (normalized units), read at a point (normalized coordinates) from the
/// pixel that holds it. Empty: no floor anywhere (the base lambda applies).
struct LambdaMap {
  cv::Mat lambda;  // CV_32FC1, rows x cols of the image; 0 where there is no floor
  double pixel = 0.0;

  bool empty() const { return lambda.empty(); }

  double at(double x, double y) const {
    if (lambda.empty()) return 0.0;
    const int col = std::clamp(static_cast<int>(std::floor(x / pixel)), 0, lambda.cols - 1);
    const int row = std::clamp(static_cast<int>(std::floor(y / pixel)), 0, lambda.rows - 1);
    return lambda.at<float>(row, col);
  }
};

}  // namespace curvesmooth
