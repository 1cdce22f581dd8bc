#pragma once
#include <curvesmooth/geometry.hpp>

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// The exact boundary of a binary mask as contours along pixel edges, in pixel coordinates (the
/// convention of geometry.hpp), with hole flags and parents; outside the image counts as background.
/// These are the "before" curves of an overlay and what smooth() starts from. Diagonal neighbours
/// give separate rings that touch at a corner.
/// \pre mask is non-empty and single-channel; foreground as smooth() reads it (non-zero, or > 0.5 for float).
/// \throw InvalidInput otherwise.
std::vector<Contour> mask_contours(const cv::Mat& mask);

/// The inverse of mask_contours: CV_8UC1 of `size`, 255 where the pixel centre (c + 0.5, r + 0.5)
/// lies inside the contours by the even-odd rule (nesting and orientation are not needed), else 0.
/// rasterize(mask_contours(m), m.size()) == (m != 0) exactly.
/// \throw InvalidInput for a non-positive size.
cv::Mat rasterize(const std::vector<Contour>& contours, cv::Size size);

/// Colours and line of draw_overlay (BGR, as OpenCV).
struct OverlayStyle {
  cv::Scalar input_colour{0, 64, 255};      // the input boundary: orange-red
  cv::Scalar smoothed_colour{255, 255, 0};  // the smoothed boundary: cyan
  int thickness_px = 1;                     // line width in pixels of the output image
  int scale = 1;                            // output is `scale` times the input size (for close-ups)
  double image_gain = 1.0;                  // the image's brightness is multiplied by this before drawing,
                                            // e.g. 0.4 so that lines stand out on a white mask; in [0, 1]
};

/// The image with the input boundary and the smoothed boundary drawn on it, anti-aliased and at
/// subpixel accuracy. The image is made 8-bit colour first: grey expanded to colour, 16-bit and float
/// scaled to 0..255 by their min and max, alpha composited over white, then multiplied by
/// style.image_gain. A contour point (x, y) in pixel coordinates lands at OpenCV's (x - 0.5, y - 0.5),
/// since OpenCV puts pixel centres at integers. The smoothed curve is drawn last.
/// \return CV_8UC3 of image.size() * style.scale.
/// \throw InvalidInput if `image` is empty or has more than 4 channels, or the style is out of range.
cv::Mat draw_overlay(const cv::Mat& image, const std::vector<Contour>& input, const std::vector<Contour>& smoothed,
                     const OverlayStyle& style = {});

}  // namespace curvesmooth
