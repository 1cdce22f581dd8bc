#pragma once
#include "front/pixel_map.hpp"

#include <curvesmooth/options.hpp>

#include <opencv2/core.hpp>

namespace curvesmooth {

/// The Gaussian scale, pixels, at which Model::Polished compares with the data (issue 8):
/// options.data_sigma_px, at most a quarter of the smoothing radius (what the blur removes must stay
/// below what TV-L1 removes anyway), and 0 for Model::Paper and for corner keeping (a blur rounds the
/// corners that mode keeps).
double data_sigma_applied(const Options& options, double radius_px);

/// The mask the fidelity term compares against: {G_sigma * mask > 1/2}, the data's indicator seen at
/// the pixel scale sigma. By the layer-cake property of TV-L1 (the 1/2 level set of its minimizer solves
/// the problem for the thresholded data) this is the paper's model with the fidelity measured against
/// the smoothed indicator: pixel-sized gaps, spurs and steps stop counting as boundary, while a straight
/// edge stays where it is. Outside the image the data is mirrored, so regions that touch the border
/// keep it. sigma 0: the mask itself.
/// \pre binary is CV_8UC1, non-zero = foreground. The result is 255 / 0.
cv::Mat data_mask(const cv::Mat& binary, double sigma_px);

/// data_mask with its scale following the local radius where a floor keeps a thin part (docs/SPEC.md, "Thin
/// parts"): sigma(x) = min(sigma, R(x) / 4), R(x) = 2 / lambda_px(x) pixels where lambda_px > 0, rounded down to
/// 1/8 px. A global blur erased the 1 to 2 px tips the floor was there to keep. lambda_px: over image pixels (a box
/// of them), or empty; each level's blur is made on that box only.
cv::Mat data_mask(const cv::Mat& binary, double sigma_px, const PixelMap& lambda_px);

/// {G_sigma * mask > 1/2} with the kernel out to 4 sigma and OpenCV's `border` outside the image (data_mask
/// mirrors; the blur + threshold baseline counts outside as background, cv::BORDER_CONSTANT).
/// \pre binary is CV_8UC1, non-zero = foreground; sigma_px > 0. The result is 255 / 0.
cv::Mat gaussian_threshold(const cv::Mat& binary, double sigma_px, int border);

/// gaussian_threshold(binary, sigma_px, border)(box), the same bits, blurring only the box grown by the kernel.
cv::Mat gaussian_threshold_in(const cv::Mat& binary, double sigma_px, int border, const cv::Rect& box);

}  // namespace curvesmooth
