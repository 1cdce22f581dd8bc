#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// The largest squared Euclidean distance (pixel centres, pixels^2) from a pixel whose `labels` value is `label` to
/// the nearest zero pixel of `inside`, nothing beyond the image counting as one (as cv::distanceTransform takes
/// it). Exact, in integers: a column pass, then the lower envelope of parabolas along each row (Meijster, Roerdink
/// and Hesselink 2000), the pixels of other labels skipped in the maximum only. -1 when `inside` has no zero pixel
/// or no pixel has the label.
/// \pre inside is CV_8UC1, labels CV_32SC1 of the same size.
long largest_squared_distance(const cv::Mat& inside, const cv::Mat& labels, int label);

}  // namespace curvesmooth
