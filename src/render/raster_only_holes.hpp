#pragma once
#include <curvesmooth/geometry.hpp>

#include <opencv2/core.hpp>

#include <functional>
#include <vector>

namespace curvesmooth {

/// Fills the mask's holes that the contours do not have. A 4-connected background region the foreground
/// encloses (not touching the image border) whose pixel centres lie in no ring of `contours` is background
/// the curve joins to the outside through a channel narrower than a pixel, between pixel centres: the raster
/// cannot show the channel, and shows an enclosed hole instead. When such a region is below the critical disk,
/// pi r^2 with r = critical_radius_px at its first pixel (pixel coordinates), it is filled, as the sub-critical
/// rule fills a ring hole that small; larger ones are left. Real holes (inside a hole ring) are never touched.
/// Returns the number of regions filled.
/// \pre mask is CV_8UC1 (0 / 255); contours in pixel coordinates.
int fill_raster_only_holes(cv::Mat& mask, const std::vector<Contour>& contours,
                           const std::function<double(double x, double y)>& critical_radius_px);

}  // namespace curvesmooth
