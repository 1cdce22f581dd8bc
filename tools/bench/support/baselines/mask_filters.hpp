#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth::baselines {

/// The simple smoothers users reach for today, on a binary mask (CV_8UC1, non-zero = foreground);
/// each returns CV_8UC1 with 255 = foreground. Parameters are in pixels.

/// Gaussian blur of the 0/1 mask with standard deviation sigma_px, then foreground where the blur > 0.5.
/// \pre sigma_px > 0.
cv::Mat blur_threshold(const cv::Mat& mask, double sigma_px);

/// Median filter with a square window of side `window_px` (odd, >= 3).
cv::Mat median_filter(const cv::Mat& mask, int window_px);

/// Morphological opening then closing with a disk of radius `radius_px` (>= 1; diameter 2 r + 1).
/// Outside the image counts as background for both.
cv::Mat open_close(const cv::Mat& mask, int radius_px);

}  // namespace curvesmooth::baselines
