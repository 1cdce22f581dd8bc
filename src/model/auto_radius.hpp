#pragma once
// `--radius auto` (issue 14, item 3): the smoothing radius read from the mask (front/noise_scale.hpp).
#include <curvesmooth/options.hpp>
#include <curvesmooth/smooth.hpp>

#include <opencv2/core.hpp>

namespace curvesmooth {

/// lambda for `binary` (the whole image, CV_8UC1, non-zero = foreground): effective_lambda(options), or, with
/// options.radius_auto and no lambda given, 2 / (R * pixel) with R read from the mask seen at the pixel scale
/// (sigma 1 px, the scale the estimate was measured at). Records the estimate in `report` when it reads one.
double model_lambda(const Options& options, const cv::Mat& binary, SmoothReport& report);

}  // namespace curvesmooth
