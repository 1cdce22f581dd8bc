#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// Components and holes of a mask before and after smoothing, and which went (issue 17: a quarter of the
/// nuclei of a label image vanished below the radius with no count). Foreground components are 4-connected,
/// as the pixel-edge rings are (diagonal neighbours are two components); holes are the 8-connected
/// background components that do not touch the image's border.
struct ComponentCounts {
  int components_in = 0, holes_in = 0;
  int components_out = 0, holes_out = 0;
  int components_removed = 0;  // input components with no output foreground pixel
  int holes_filled = 0;        // input holes with no output background pixel
};

/// By runs (src/front/pixel_components.hpp), with no label image.
/// Masks: non-zero = foreground. \throw InvalidInput unless both are CV_8UC1 of one size.
ComponentCounts count_components(const cv::Mat& input, const cv::Mat& output);

}  // namespace curvesmooth
