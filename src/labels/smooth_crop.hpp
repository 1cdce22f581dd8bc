#pragma once
#include <curvesmooth/options.hpp>
#include <curvesmooth/smooth.hpp>

#include <opencv2/core.hpp>

namespace curvesmooth {

/// The level set of one binary crop of a larger image, smoothed with the larger image's units.
struct CropLevelSet {
  cv::Mat phi;          // CV_64FC1 of the crop's size: phi at each pixel centre, normalized units of the
                        // whole image (pixel size `pixel`), negative inside
  SmoothReport report;  // lambda = the one passed in
};

/// Smooths the foreground of `binary` (a crop, CV_8UC1, non-zero = inside; seen at the data scale of
/// front/data_mask.hpp first, as smooth() does) on its own adaptive or
/// uniform mesh of [0, cols * pixel] x [0, rows * pixel], with the given lambda and pixel size of the
/// whole image: so min_size_px, h and lambda mean what they mean for the whole image, and values of
/// different crops compare. The initial mesh size is options.h0 capped at a quarter of the crop's
/// longer side (a small crop of a large image still starts with a few triangles across it).
/// An empty crop gives phi = +infinity, a full one phi = -infinity (Trivial reports).
CropLevelSet smooth_crop(const cv::Mat& binary, double pixel, double lambda, const Options& options);

}  // namespace curvesmooth
