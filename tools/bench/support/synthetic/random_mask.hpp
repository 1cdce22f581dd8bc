#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth::synthetic {

/// A mask of independent random pixels, each foreground (255) with probability 1/2: the solver's worst case, its
/// boundary everywhere. Seeded, so the same mask on every run.
cv::Mat random_mask(int rows, int cols, unsigned seed);

}  // namespace curvesmooth::synthetic
