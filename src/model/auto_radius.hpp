#pragma once
// `--radius auto` (issue 14, item 3): the smoothing radius read from the mask (front/noise_scale.hpp).
#include <curvesmooth/options.hpp>
#include <curvesmooth/smooth.hpp>

#include <opencv2/core.hpp>

namespace curvesmooth {

/// Whether the radius is to be read from the mask: no lambda given, and radius_px 0 (the default) or radius_auto.
inline bool reads_radius(const Options& options) {
  return !(options.lambda > 0.0) && (options.radius_auto || options.radius_px == 0.0);
}

/// lambda for `binary` (the whole image, CV_8UC1, non-zero = foreground): `lambda` (effective_lambda, already
/// resolved by the caller), or when reads_radius(options), 2 / (R * pixel) with R read from the mask seen at the
/// pixel scale (AutoRadiusSettings::data_sigma_px, the scale the estimate was measured at), recording the estimate
/// in `report`.
double model_lambda(double lambda, const Options& options, const cv::Mat& binary, SmoothReport& report);

}  // namespace curvesmooth
