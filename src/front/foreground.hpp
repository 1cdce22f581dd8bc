#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// The foreground of a single-channel mask as CV_8UC1 0/255: non-zero for the integer depths (8, 16 and
/// 32 bit, signed or not), > 0.5 for float and double (a 0/1 mask or a probability map; NaN is background).
/// An 8-bit mask that is 0/255 already is returned as it is (its data shared, not copied): read the result, do not
/// write to it.
/// \throw InvalidInput for an empty or multi-channel mask; the message names its type ("CV_8UC3").
cv::Mat foreground(const cv::Mat& mask);

}  // namespace curvesmooth
