#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// Makes a mask's topology that of the level set it came from, under the usual convention
/// (foreground 8-connected, background 4-connected, as in cv::findContours). Two foreground pixels
/// that touch only at a corner count as connected; when phi at that corner (the mean of the four
/// pixel centres around it, the bilinear value) is >= 0, the curve passes between them and the
/// background runs through the corner, so the pixel of the pair with the larger phi (the one nearer
/// the boundary) is cleared. Repeated until no such pair is left; returns how many pixels were cleared.
/// \pre mask is CV_8UC1 (0 / 255) and phi_at_centres the CV_64FC1 phi it was thresholded from, same size.
int clear_diagonal_contacts(cv::Mat& mask, const cv::Mat& phi_at_centres);

}  // namespace curvesmooth
