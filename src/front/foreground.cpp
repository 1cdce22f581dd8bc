#include "front/foreground.hpp"

#include <curvesmooth/errors.hpp>

#include <string>

namespace curvesmooth {

cv::Mat foreground(const cv::Mat& mask) {
  if (mask.empty()) throw InvalidInput("mask is empty");
  if (mask.channels() != 1)
    throw InvalidInput("mask must be single-channel, got " + cv::typeToString(mask.type()) +
                       " (convert colour images with threshold_image)");
  cv::Mat binary;
  if (mask.depth() == CV_32F || mask.depth() == CV_64F)
    cv::compare(mask, 0.5, binary, cv::CMP_GT);  // comparisons with NaN are false: background
  else
    cv::compare(mask, 0, binary, cv::CMP_NE);
  return binary;
}

}  // namespace curvesmooth
