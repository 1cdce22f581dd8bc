#pragma once
#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// One connected component of a binary image: how many pixels, and the smallest rectangle that holds them.
struct PixelComponent {
  int area = 0;
  cv::Rect box;
};

/// The connected components of the non-zero pixels of an 8-bit image, labelled as cv::connectedComponents labels
/// them (0 = a zero pixel, components 1 .. count - 1 in order of their first pixel in raster order).
struct PixelComponents {
  cv::Mat labels;                          // CV_32SC1, the image's size
  std::vector<PixelComponent> components;  // per label; [0] describes the zero pixels
  int count() const { return static_cast<int>(components.size()); }
};

/// cv::connectedComponentsWithStats without its centroids, which it sums per pixel in doubles: on a 4 Mpx mask
/// 28 ms against 4 ms for the labels alone. The areas and boxes are summed here over each row's runs of one label.
/// \pre image is CV_8UC1; connectivity is 4 or 8.
PixelComponents pixel_components(const cv::Mat& image, int connectivity);

/// The connected components of an 8-bit image's non-zero pixels as runs, with no label image (4 bytes a pixel):
/// each row's runs, row after row, joined by a union-find over the runs of consecutive rows.
struct RunComponents {
  struct Run {
    int y = 0, x0 = 0, x1 = 0;  // the pixels [x0, x1) of row y
  };
  std::vector<Run> runs;
  std::vector<int> component;  // per run: its component, 0 .. count - 1, numbered in the order of their first runs
  int count = 0;
};

/// \pre image is CV_8UC1; connectivity is 4 or 8.
RunComponents run_components(const cv::Mat& image, int connectivity);

/// The runs of each component of a RunComponents together, with its bounding box and pixel count.
struct ComponentRuns {
  std::vector<cv::Rect> box;
  std::vector<long> area;
  std::vector<int> begin;  // component c's runs: runs[order[e]] for e in [begin[c], begin[c + 1]), in row order
  std::vector<int> order;

  /// 255 at component c's pixels on `window` (image coordinates, holding c's box), 0 elsewhere.
  cv::Mat mask(const RunComponents& components, int c, const cv::Rect& window) const;
};

ComponentRuns component_runs(const RunComponents& components);

/// 255 at the pixels of the connected components of image's non-zero pixels with at least min_area pixels, 0
/// elsewhere (by run_components).
/// \pre image is CV_8UC1; connectivity is 4 or 8.
cv::Mat components_at_least(const cv::Mat& image, int connectivity, double min_area);

}  // namespace curvesmooth
