#include "synthetic/random_mask.hpp"

namespace curvesmooth::synthetic {

cv::Mat random_mask(int rows, int cols, unsigned seed) {
  cv::Mat mask(rows, cols, CV_8UC1);
  cv::RNG(seed).fill(mask, cv::RNG::UNIFORM, 0, 2);
  return mask * 255;
}

}  // namespace curvesmooth::synthetic
