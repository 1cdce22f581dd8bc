#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// How a grey-level image becomes a binary mask (a two-valued image is a mask already).
enum class ThresholdMethod {
  Otsu,      // global threshold that maximizes the between-class variance (Otsu 1979); the default
  Fixed,     // foreground where the intensity is > ThresholdOptions::value
  Adaptive,  // cv::adaptiveThreshold: foreground where the intensity is above its local Gaussian mean
};

/// Options of `threshold_image`. Intensities are in the image's own range (0..255 for 8 bit,
/// 0..65535 for 16 bit, as stored for float images).
struct ThresholdOptions {
  ThresholdMethod method = ThresholdMethod::Otsu;
  double value = 127.0;          // Fixed: foreground where intensity > value
  int adaptive_block_px = 0;     // Adaptive: odd neighbourhood size >= 3 in pixels; 0 = about 1/8 of the shorter side
  double adaptive_offset = 4.0;  // Adaptive: foreground needs intensity > local mean + offset (on a 0..255 scale)
  bool invert = false;           // swap foreground and background after thresholding
  double blur_sigma_px = 0.0;    // Gaussian pre-blur of grey-level images (pixels); 0 = none; masks are never blurred
};

/// Turns any image OpenCV reads into a binary mask (CV_8UC1, 255 = foreground, same size).
/// - Colour (3 channels) is converted to grey (BT.601 luma); with an alpha channel (2 or 4 channels)
///   that is not constant, the alpha is the intensity (the shape is what is opaque); a constant alpha
///   is ignored.
/// - An image with at most two distinct intensities is a mask as it is: the larger value is
///   foreground; a constant image is all foreground when non-zero, all background when zero.
/// - Anything else is thresholded by `options.method`, after the optional pre-blur.
/// - Non-finite pixels (NaN, +-inf in float images) take no part in choosing the threshold (nor in
///   deciding two-valued or constant) and are background before `invert`; count_non_finite counts them.
/// `options.invert` applies in every case.
/// \throw InvalidInput if `image` is empty, has more than 4 channels, or an option is out of range.
cv::Mat threshold_image(const cv::Mat& image, const ThresholdOptions& options = {});

/// Pixels of `image` with a NaN or infinite sample in any channel (0 for integer images).
int count_non_finite(const cv::Mat& image);

/// Checks the range of every ThresholdOptions field; the message names the field and its value.
/// \throw InvalidInput on the first bad field.
void validate(const ThresholdOptions& options);

}  // namespace curvesmooth
