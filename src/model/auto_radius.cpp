#include "model/auto_radius.hpp"

#include "front/data_mask.hpp"
#include "front/noise_scale.hpp"

#include <algorithm>

namespace curvesmooth {

double model_lambda(const Options& options, const cv::Mat& binary, SmoothReport& report) {
  const double lambda = effective_lambda(options, binary.cols, binary.rows);
  if (!options.radius_auto || options.lambda > 0.0) return lambda;
  const NoiseScale noise = estimate_noise_scale(data_mask(binary, 1.0));
  report.radius_auto = true;
  report.noise_boundary_px = noise.boundary_px;
  report.noise_speck_px = noise.speck_px;
  return 2.0 / (noise.radius_px * (1.0 / std::max(binary.cols, binary.rows)));
}

}  // namespace curvesmooth
