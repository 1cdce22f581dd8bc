#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// The largest squared Euclidean distance (pixel centres, pixels^2) from a pixel of `region` (its non-zero pixels) to
/// the nearest zero pixel of `inside`, nothing beyond the image counting as one (as cv::distanceTransform takes
/// it). Exact, in integers: a column pass, then the lower envelope of parabolas along each row (Meijster, Roerdink
/// and Hesselink 2000), read at the region's pixels only. -1 when `inside` has no zero pixel or region is empty.
/// `threads` share the one transform's columns, then its rows (the same value for any number): more than 1 for a
/// large region, 1 inside a loop over many. \pre inside and region are CV_8UC1 of the same size.
long largest_squared_distance(const cv::Mat& inside, const cv::Mat& region, int threads = 1);

/// The same transform's smallest value at the region's pixels; -1 as above.
long smallest_squared_distance(const cv::Mat& inside, const cv::Mat& region, int threads = 1);

}  // namespace curvesmooth
