#include "baselines/mask_filters.hpp"

#include <curvesmooth/errors.hpp>

#include "front/data_mask.hpp"

#include <opencv2/imgproc.hpp>

#include <string>

namespace curvesmooth::baselines {

namespace {

cv::Mat binary(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) throw InvalidInput("baselines: mask must be non-empty CV_8UC1");
  cv::Mat out;
  cv::compare(mask, 0, out, cv::CMP_NE);
  return out;
}

}  // namespace

cv::Mat blur_threshold(const cv::Mat& mask, double sigma_px) {
  if (!(sigma_px > 0)) throw InvalidInput("blur_threshold: sigma_px must be > 0, got " + std::to_string(sigma_px));
  return gaussian_threshold(binary(mask), sigma_px, cv::BORDER_CONSTANT);  // outside the image is background
}

cv::Mat median_filter(const cv::Mat& mask, int window_px) {
  if (window_px < 3 || window_px % 2 == 0)
    throw InvalidInput("median_filter: window_px must be odd and >= 3, got " + std::to_string(window_px));
  // cv::medianBlur replicates the border; pad with background instead, as the other peers see it.
  const int half = window_px / 2;
  cv::Mat padded;
  cv::copyMakeBorder(binary(mask), padded, half, half, half, half, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat filtered;
  cv::medianBlur(padded, filtered, window_px);
  return filtered(cv::Rect(half, half, mask.cols, mask.rows)).clone();
}

cv::Mat open_close(const cv::Mat& mask, int radius_px) {
  if (radius_px < 1) throw InvalidInput("open_close: radius_px must be >= 1, got " + std::to_string(radius_px));
  const cv::Mat disk =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius_px + 1, 2 * radius_px + 1));
  const int pad = 2 * radius_px + 1;
  cv::Mat padded;
  cv::copyMakeBorder(binary(mask), padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat opened, closed;
  cv::morphologyEx(padded, opened, cv::MORPH_OPEN, disk, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::morphologyEx(opened, closed, cv::MORPH_CLOSE, disk, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return closed(cv::Rect(pad, pad, mask.cols, mask.rows)).clone();
}

}  // namespace curvesmooth::baselines
