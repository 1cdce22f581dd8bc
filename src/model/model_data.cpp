#include "model/model_data.hpp"

#include "critical_radius.hpp"
#include "front/data_mask.hpp"
#include "front/isolated_specks.hpp"
#include "front/thin_parts.hpp"
#include "model/model_settings.hpp"

namespace curvesmooth {

namespace {

// Clears the isolated specks from the data mask, never from the caller's mask (data_mask at sigma 0 is `binary`).
ClearedSpecks cleared_specks(cv::Mat& mask, const cv::Mat& binary, double radius_px, const cv::Mat& lambda_px,
                             const Options& options) {
  if (!clears_isolated_specks(options)) return {};
  if (mask.data == binary.data) mask = mask.clone();
  return clear_isolated_specks(mask, radius_px, lambda_px);
}

}  // namespace

ModelData model_data(const cv::Mat& binary, double data_sigma, double lambda, double pixel, const Options& options) {
  ModelData data;
  const double radius_px = critical_radius_px(lambda, pixel);
  if (!keeps_thin_parts(options)) {
    data.mask = data_mask(binary, data_sigma);
    data.cleared = cleared_specks(data.mask, binary, radius_px, cv::Mat(), options);
    return data;
  }
  // Thin parts are found on the mask as given, and the data blur follows their local radius: blurred first, a
  // tip 1 to 2 px wide was gone before it could be found.
  const ThinParts thin = find_thin_parts(binary, radius_px, model_settings().thin);
  data.mask = data_mask(binary, data_sigma, thin.lambda_px);
  data.thin_parts = thin.foreground + thin.background;
  data.cleared = cleared_specks(data.mask, binary, radius_px, thin.lambda_px, options);
  if (thin.lambda_px.empty()) return data;
  data.floor.value = thin.lambda_px / pixel;  // pixel units to normalized: lambda = 2 / (R px * pixel)
  data.floor.pixel = pixel;
  return data;
}

}  // namespace curvesmooth
