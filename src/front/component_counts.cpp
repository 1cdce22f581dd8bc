#include <curvesmooth/component_counts.hpp>
#include <curvesmooth/errors.hpp>

#include "front/pixel_components.hpp"

#include <algorithm>
#include <vector>

namespace curvesmooth {

namespace {

// Per background component (by runs, no label image: at 4096 px OpenCV's four labellings touched 170 MB and took
// 0.08 s warm, 0.5 s cold): whether it is a hole, touching no side of the image.
std::vector<char> holes(const RunComponents& background, const cv::Mat& image) {
  std::vector<char> hole(static_cast<std::size_t>(background.count), 1);
  for (std::size_t k = 0; k < background.runs.size(); ++k) {
    const RunComponents::Run& run = background.runs[k];
    if (run.y == 0 || run.y == image.rows - 1 || run.x0 == 0 || run.x1 == image.cols) hole[background.component[k]] = 0;
  }
  return hole;
}

// How many of the `counted` components have none of `kept`'s `pixels`.
int without(const RunComponents& found, const std::vector<char>& counted, const cv::Mat& kept, RunPixels pixels) {
  std::vector<char> seen(found.count, 0);
  for (std::size_t k = 0; k < found.runs.size(); ++k) {
    const RunComponents::Run& run = found.runs[k];
    const int c = found.component[k];
    if (!seen[c] && next_pixel(kept.ptr<unsigned char>(run.y), run.x0, run.x1, pixels) < run.x1) seen[c] = 1;
  }
  int missing = 0;
  for (int c = 0; c < found.count; ++c) missing += counted[c] && !seen[c];
  return missing;
}

}  // namespace

ComponentCounts count_components(const cv::Mat& input, const cv::Mat& output) {
  if (input.type() != CV_8UC1 || output.type() != CV_8UC1 || input.size() != output.size())
    throw InvalidInput("count_components needs two 8-bit single-channel masks of one size");
  ComponentCounts counts;
  const RunComponents foreground = run_components(input, 4);
  counts.components_in = foreground.count;
  counts.components_removed = without(foreground, std::vector<char>(foreground.count, 1), output, RunPixels::NonZero);
  const RunComponents background = run_components(input, 8, RunPixels::Zero);
  const std::vector<char> hole = holes(background, input);
  counts.holes_in = static_cast<int>(std::count(hole.begin(), hole.end(), 1));
  counts.holes_filled = without(background, hole, output, RunPixels::Zero);
  counts.components_out = run_components(output, 4).count;
  const std::vector<char> hole_out = holes(run_components(output, 8, RunPixels::Zero), output);
  counts.holes_out = static_cast<int>(std::count(hole_out.begin(), hole_out.end(), 1));
  return counts;
}

}  // namespace curvesmooth
