#pragma once
#include <opencv2/core.hpp>

#include <algorithm>
#include <vector>

namespace curvesmooth {

/// The connected components of an 8-bit image's non-zero pixels as runs, with no label image (4 bytes a pixel):
/// each row's runs, row after row, joined by a union-find over the runs of consecutive rows.
struct RunComponents {
  struct Run {
    int y = 0, x0 = 0, x1 = 0;  // the pixels [x0, x1) of row y

    /// Sets the run's pixels of an 8-bit `image` whose pixel (0, 0) is the image's `origin` to `value`.
    void fill(cv::Mat& image, unsigned char value, cv::Point origin = {}) const {
      unsigned char* row = image.ptr<unsigned char>(y - origin.y);
      std::fill(row + (x0 - origin.x), row + (x1 - origin.x), value);
    }
  };
  std::vector<Run> runs;
  std::vector<int> component;  // per run: its component, 0 .. count - 1, numbered in the order of their first runs
  int count = 0;
};

/// Which pixels of an 8-bit image make up the regions whose components run_components finds.
enum class RunPixels { NonZero, Zero };

/// The first x in [x, end) whose pixel is of `pixels`, else end (x <= end); eight pixels at a time where it can.
int next_pixel(const unsigned char* row, int x, int end, RunPixels pixels);

/// \pre image is CV_8UC1; connectivity is 4 or 8.
RunComponents run_components(const cv::Mat& image, int connectivity, RunPixels pixels = RunPixels::NonZero);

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
