#include "labels/smooth_crop.hpp"

#include "critical_radius.hpp"
#include "front/data_mask.hpp"
#include "front/mask_boundary.hpp"
#include "model/model.hpp"
#include "model/model_data.hpp"
#include "model/model_settings.hpp"
#include "render/sample_phi.hpp"
#include "seconds_since.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace curvesmooth {

CropLevelSet smooth_crop(const cv::Mat& label_mask, double pixel, double lambda, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  CropLevelSet crop;
  const double radius_px = critical_radius_px(lambda, pixel);
  crop.report.lambda = lambda;
  crop.report.radius_px = radius_px;
  const double data_sigma = data_sigma_applied(options, radius_px);
  crop.report.data_sigma_px = data_sigma;
  const ModelData data = model_data(label_mask, data_sigma, lambda, pixel, options);
  const cv::Mat& binary = data.mask;
  const int inside = cv::countNonZero(binary);
  if (inside == 0 || inside == binary.rows * binary.cols) {
    const double infinity = std::numeric_limits<double>::infinity();
    crop.phi = cv::Mat(binary.size(), CV_64FC1, cv::Scalar(inside == 0 ? infinity : -infinity));
    crop.report.stop = StopReason::Trivial;
    return crop;
  }
  const std::vector<Polyline> curves = scaled(mask_boundary(binary), pixel);
  Options crop_options = options;
  crop_options.h0 =
      std::min(options.h0, model_settings().labels.crop_start_size * pixel * std::max(binary.cols, binary.rows));
  LevelSetSolution solution =
      run_model(curves, binary.cols * pixel, binary.rows * pixel, pixel, lambda, crop_options, data.floor);
  crop.phi = sample_phi(solution.mesh, solution.phi, binary.cols, binary.rows, pixel);
  crop.report = std::move(solution.report);
  crop.report.lambda = lambda;
  crop.report.radius_px = radius_px;
  crop.report.data_sigma_px = data_sigma;
  crop.report.thin_parts = data.thin_parts;
  crop.report.specks_cleared = data.cleared.components + data.cleared.holes;
  crop.report.seconds = seconds_since(start);
  return crop;
}

}  // namespace curvesmooth
