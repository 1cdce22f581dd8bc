#pragma once
#include <curvesmooth/geometry.hpp>

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// Closed rings bounding {d < 0} for a field d sampled at the pixel centres of a crop whose top-left
/// pixel is `origin` in the whole image: marching triangles on the grid of pixel centres, extended
/// by one row of nodes on each side of the crop that copies the nearest centre (so a region that
/// reaches the crop's side is closed along it, as a mask's boundary is along the image's side).
/// By construction a pixel centre is inside the rings (even-odd) exactly when d < 0 there.
/// Returned in pixel coordinates of the whole image, with hole flags and parents (indices into the
/// returned vector).
/// \pre d is CV_64FC1, finite.
std::vector<Contour> field_contours(const cv::Mat& d, cv::Point origin);

}  // namespace curvesmooth
