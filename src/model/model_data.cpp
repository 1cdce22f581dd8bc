#include "model/model_data.hpp"

#include "critical_radius.hpp"
#include "front/data_mask.hpp"
#include "front/thin_parts.hpp"
#include "model/model_settings.hpp"

#include <opencv2/imgproc.hpp>

namespace curvesmooth {

namespace {

// The thin parts of `binary` into data.floor and data.thin_parts (with options.keep_thin); returns their lambda
// floor in pixel units over image pixels (empty when none), which the data blur follows. With `closed`, the mask with the parts' gaps
// closed goes there (left empty when there are none).
PixelMap add_thin_parts(ModelData& data, const cv::Mat& binary, double radius_px, double pixel, const Options& options,
                        cv::Mat* closed = nullptr) {
  if (!keeps_thin_parts(options)) return PixelMap();
  const ThinParts thin = find_thin_parts(binary, radius_px, model_settings().thin);
  if (closed && (!thin.joined.empty() || !thin.cut.empty())) {
    *closed = binary.clone();
    if (!thin.joined.empty()) closed->setTo(255, thin.joined);
    if (!thin.cut.empty()) closed->setTo(0, thin.cut);
  }
  data.thin_parts = thin.foreground + thin.background;
  if (!thin.lambda_px.empty()) {
    // Kept on the box of the pixels it raises only; pixel units to normalized: lambda = 2 / (R px * pixel).
    const cv::Rect box = cv::boundingRect(thin.lambda_px.value > 0.0f);
    data.floor.value = thin.lambda_px.value(box) / pixel;
    data.floor.origin = thin.lambda_px.origin + box.tl();
    data.floor.image = thin.lambda_px.image;
    data.floor.pixel = pixel;
  }
  return thin.lambda_px;
}

}  // namespace

ModelData model_data(const cv::Mat& binary, double data_sigma, double lambda, double pixel, const Options& options) {
  ModelData data;
  const double radius_px = critical_radius_px(lambda, pixel);
  // Thin parts are found on the mask as given, and the data blur follows their local radius: blurred first, a
  // tip 1 to 2 px wide was gone before it could be found. Their gaps are closed before the blur.
  cv::Mat closed;
  const PixelMap thin_px = add_thin_parts(data, binary, radius_px, pixel, options, &closed);
  data.mask = data_mask(closed.empty() ? binary : closed, data_sigma, thin_px);
  if (clears_isolated_specks(options)) {
    if (data.mask.data == binary.data) data.mask = data.mask.clone();  // data_mask at sigma 0 is `binary` itself
    data.cleared = clear_isolated_specks(data.mask, radius_px, thin_px);
  }
  return data;
}

ModelData curve_model_data(const cv::Mat& raster, double lambda, double pixel, const Options& options) {
  ModelData data;
  add_thin_parts(data, raster, critical_radius_px(lambda, pixel), pixel, options);
  return data;
}

}  // namespace curvesmooth
