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

/// Whether no zero pixel of `inside` lies at a squared distance below `squared` from pixel p (what lies beyond the
/// image is none, as above): then p's squared distance to the nearest one is at least `squared`, and so is the
/// largest over any region that holds p. Reads the disk's pixels only. \pre inside is CV_8UC1; p in it.
bool no_zero_within(const cv::Mat& inside, cv::Point p, long squared);

/// Whether the largest squared distance (as largest_squared_distance) is proved below `squared` on a grid of cells
/// of side a = max(1, floor(sqrt(squared) / 16)): the largest squared distance in cells from a cell holding a region
/// pixel to one holding a zero pixel, D, bounds every region pixel's distance by a sqrt(D) + (a - 1) sqrt 2. False
/// when that bound does not prove it (not an answer). Reads the pixels once and transforms the cells.
/// \pre as largest_squared_distance.
bool largest_squared_distance_below(const cv::Mat& inside, const cv::Mat& region, long squared);

/// The same transform's smallest value at the region's pixels; -1 as above.
long smallest_squared_distance(const cv::Mat& inside, const cv::Mat& region, int threads = 1);

}  // namespace curvesmooth
