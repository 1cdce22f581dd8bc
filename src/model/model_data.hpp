#pragma once
// What the model fits: the data mask and the lambda floor that keeps thin parts (issue 14). smooth() and the
// label path build it from a mask; smooth_contours() from its rasterized curves (the floor only).
#include "front/pixel_map.hpp"

#include <curvesmooth/options.hpp>

#include <opencv2/core.hpp>

namespace curvesmooth {

struct ModelData {
  cv::Mat mask;       // 255 / 0: the mask the fidelity compares with
  PixelMap floor;    // where thin parts are kept (empty when none or when options do not keep them)
  int thin_parts = 0;
};

/// The data mask is data_mask(binary, data_sigma); for Model::Polished with options.keep_thin, thin parts are
/// found on it (front/thin_parts.hpp). The blur keeps a straight band 2 px wide or wider at its width (a 3 px
/// band stays 3 px, a 2 px band 1.9 px) and joins fragments one pixel apart, so a band cut by pixel noise is
/// measured as one part.
/// \param lambda, pixel: normalized, as the solver takes them (pixel = 1 / the image's longer side).
ModelData model_data(const cv::Mat& binary, double data_sigma, double lambda, double pixel, const Options& options);

/// Whether model_data looks for thin parts: Model::Polished with options.keep_thin.
inline bool keeps_thin_parts(const Options& options) { return options.model == Model::Polished && options.keep_thin; }

}  // namespace curvesmooth
