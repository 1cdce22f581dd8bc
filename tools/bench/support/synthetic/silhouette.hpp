#pragma once
#include "level_set/signed_distance.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth::synthetic {

/// A clean outline of a real binary silhouette (e.g. samples/skimage_horse.png), fitted into a square frame.
/// The mask's pixel-edge boundary is resampled every 0.5 px and smoothed along each ring by a Gaussian of
/// sigma 1 px (source pixels), which removes the staircase and moves a straight edge by nothing; then the rings
/// are scaled uniformly so the larger side spans `fill` of `frame_px` and centred. Pixel units of the frame.
/// \pre mask is CV_8UC1 and not empty, non-zero = foreground.
std::vector<Polyline> silhouette_outline(const cv::Mat& mask, double frame_px, double fill);

}  // namespace curvesmooth::synthetic
