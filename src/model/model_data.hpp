#pragma once
// What the model fits: the data mask and the lambda floor that keeps thin parts (issue 14). smooth() and the
// label path build it from a mask; smooth_contours() from its rasterized curves (the floor only).
#include "front/isolated_specks.hpp"
#include "front/pixel_map.hpp"

#include <curvesmooth/options.hpp>

#include <opencv2/core.hpp>

namespace curvesmooth {

struct ModelData {
  cv::Mat mask;       // 255 / 0: the mask the fidelity compares with
  PixelMap floor;    // where thin parts are kept (empty when none or when options do not keep them)
  int thin_parts = 0;
  ClearedSpecks cleared;  // Model::Polished: isolated specks no minimizer keeps, cleared before the mesh sees them
};

/// The data mask is data_mask(binary, data_sigma). For Model::Polished with options.keep_thin, thin parts are
/// found on the mask as given (front/thin_parts.hpp), their one-pixel gaps are closed in it, and the blur follows
/// their local radius there (data_mask's lambda_px overload): blurred first, a 1 px line was erased before it
/// could be found. For
/// Model::Polished without corners the isolated specks no minimizer keeps are then cleared from it
/// (front/isolated_specks.hpp).
/// \param lambda, pixel: normalized, as the solver takes them (pixel = 1 / the image's longer side).
ModelData model_data(const cv::Mat& binary, double data_sigma, double lambda, double pixel, const Options& options);

/// For smooth_contours(), whose data are the curves themselves: the thin parts' floor read from the curves'
/// raster, and no data mask (nothing is blurred or cleared).
ModelData curve_model_data(const cv::Mat& raster, double lambda, double pixel, const Options& options);

/// Whether model_data clears isolated specks: Model::Polished without corner keeping (the corner field raises
/// lambda where front/isolated_specks.hpp does not look).
inline bool clears_isolated_specks(const Options& options) {
  return options.model == Model::Polished && !options.corners;
}

/// Whether model_data looks for thin parts: Model::Polished with options.keep_thin.
inline bool keeps_thin_parts(const Options& options) { return options.model == Model::Polished && options.keep_thin; }

}  // namespace curvesmooth
