#pragma once
#include "geometry/polyline.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// The exact boundary of a binary mask: rings along pixel edges ("crack edges"), in pixel
/// coordinates (pixel (c, r) is the square [c, c+1) x [r, r+1)), outside the image counted as
/// background. Outer rings have positive shoelace area, holes negative; diagonal neighbours are
/// separate rings (they touch at a corner). Collinear points are merged, so a ring holds corners only.
/// By construction a pixel centre is inside by the even-odd rule exactly when its pixel is foreground.
/// \pre mask is CV_8UC1, non-zero = foreground.
std::vector<Polyline> mask_boundary(const cv::Mat& mask);

}  // namespace curvesmooth
