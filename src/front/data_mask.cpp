#include "front/data_mask.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace curvesmooth {

double data_sigma_applied(const Options& options, double radius_px) {
  if (options.model != Model::Polished || options.corners) return 0.0;
  return std::min(options.data_sigma_px, 0.25 * radius_px);
}

cv::Mat data_mask(const cv::Mat& binary, double sigma_px) {
  if (!(sigma_px > 0.0)) return binary;
  // BORDER_REFLECT mirrors about the image's edge, so an edge that meets the border at a right angle
  // sees no border at all.
  return gaussian_threshold(binary, sigma_px, cv::BORDER_REFLECT);
}

cv::Mat gaussian_threshold(const cv::Mat& binary, double sigma_px, int border) {
  cv::Mat foreground, unit;
  cv::compare(binary, 0, foreground, cv::CMP_NE);
  foreground.convertTo(unit, CV_32F, 1.0 / 255.0);
  const int half = static_cast<int>(std::ceil(4.0 * sigma_px));
  cv::Mat blurred;
  cv::GaussianBlur(unit, blurred, cv::Size(2 * half + 1, 2 * half + 1), sigma_px, sigma_px, border);
  cv::Mat out;
  cv::compare(blurred, 0.5f, out, cv::CMP_GT);
  return out;
}

}  // namespace curvesmooth
