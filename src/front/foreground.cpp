#include "front/foreground.hpp"

#include <curvesmooth/errors.hpp>

#include <string>

namespace curvesmooth {

namespace {

// Whether every pixel of an 8-bit single-channel mask is 0 or 255 (v + 1 wraps 255 to 0: both are at most 1).
bool is_zero_or_255(const cv::Mat& mask) {
  for (int r = 0; r < mask.rows; ++r) {
    const unsigned char* row = mask.ptr<unsigned char>(r);
    unsigned char other = 0;
    for (int c = 0; c < mask.cols; ++c) other |= static_cast<unsigned char>(row[c] + 1) > 1;
    if (other) return false;
  }
  return true;
}

}  // namespace

cv::Mat foreground(const cv::Mat& mask) {
  if (mask.empty()) throw InvalidInput("mask is empty");
  if (mask.channels() != 1)
    throw InvalidInput("mask must be single-channel, got " + cv::typeToString(mask.type()) +
                       " (convert colour images with threshold_image)");
  if (mask.depth() == CV_8U && is_zero_or_255(mask)) return mask;  // already the answer: no copy (4 MB at 2048 px)
  cv::Mat binary;
  if (mask.depth() == CV_32F || mask.depth() == CV_64F)
    cv::compare(mask, 0.5, binary, cv::CMP_GT);  // comparisons with NaN are false: background
  else
    cv::compare(mask, 0, binary, cv::CMP_NE);
  return binary;
}

}  // namespace curvesmooth
