#include "model/auto_radius.hpp"

#include "critical_radius.hpp"
#include "front/data_mask.hpp"
#include "front/noise_scale.hpp"
#include "model/model_settings.hpp"

#include <algorithm>

namespace curvesmooth {

double model_lambda(double lambda, const Options& options, const cv::Mat& binary, SmoothReport& report) {
  if (!reads_radius(options)) return lambda;
  const AutoRadiusSettings& settings = model_settings().auto_radius;
  const NoiseScale noise = estimate_noise_scale(data_mask(binary, settings.data_sigma_px), settings.noise);
  report.radius_auto = true;
  report.noise_boundary_px = noise.boundary_px;
  report.noise_speck_px = noise.speck_px;
  return lambda_for_radius_px(noise.radius_px, 1.0 / std::max(binary.cols, binary.rows));
}

}  // namespace curvesmooth
