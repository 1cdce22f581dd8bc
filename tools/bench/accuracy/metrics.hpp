#pragma once
#include "level_set/signed_distance.hpp"

#include <opencv2/core.hpp>

#include <utility>
#include <vector>

namespace curvesmooth::bench {

constexpr double kMissingPx = 50.0;  // distance charged for an empty output (clean shapes are never empty)

/// Pixel (c, r) is foreground when its centre is inside the curves (even-odd rule); curves in pixel units.
cv::Mat rasterize_px(const std::vector<Polyline>& curves_px, int size);

/// Scores of one output against the clean outline, in pixels.
struct Score {
  double mean = 0;     // mean symmetric boundary distance (samples every 0.25 px)
  double p95 = 0;      // the larger of the two directed 95th percentiles of point-to-curve distance
  double turning = 0;  // total |turning angle| over the clean mask's, both measured on 1 px arc, sigma 2 px
  int components_wrong = 0;  // |foreground components - clean's| + |holes - clean's|
};

/// What an output is measured against: the clean outline, its distance tree, turning and topology.
struct Reference {
  std::vector<Polyline> clean;
  SegmentDistance clean_distance;
  double clean_turning;
  std::pair<int, int> clean_topology;  // (8-connected foreground components, 4-connected holes)
};

Reference make_reference(const std::vector<Polyline>& clean, const cv::Mat& clean_mask);

/// An output given as curves (sub-pixel contours, potrace's paths) with the mask that goes with them.
Score score_curves(const std::vector<Polyline>& curves, const cv::Mat& mask, const Reference& ref);

/// An output given as a mask, scored on its pixel-edge boundary.
Score score_mask(const cv::Mat& mask, const Reference& ref);

}  // namespace curvesmooth::bench
