#pragma once
#include <opencv2/core.hpp>

#include <functional>

namespace curvesmooth {

/// phi at a point given in pixel units (x right, y down; pixel (c, r) is [c, c+1) x [r, r+1)).
using PhiAtPixel = std::function<double(double x, double y)>;

/// Brings a mask's topology closer to that of the level set it came from, under the usual convention
/// (foreground 8-connected, background 4-connected, as in cv::findContours). Two foreground pixels that
/// touch only at a corner count as connected; when phi at that corner is >= 0 the curve passes between
/// them and the background runs through the corner, so the pixel of the pair with the larger phi at
/// its centre (the one nearer the boundary) is cleared. Repeated until no such pair is left; returns how
/// many pixels were cleared. A one-pixel component can go this way (it is then below any critical size).
/// phi is asked for only at such pairs, which are rare.
/// \pre mask is CV_8UC1 (0 / 255).
int clear_diagonal_contacts(cv::Mat& mask, const PhiAtPixel& phi_at);

}  // namespace curvesmooth
