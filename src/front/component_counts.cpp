#include <curvesmooth/component_counts.hpp>
#include <curvesmooth/errors.hpp>

#include "front/pixel_components.hpp"

#include <vector>

namespace curvesmooth {

namespace {

// The components of `image`'s `pixels` by runs (no label image: at 4096 px OpenCV's four labellings touched
// 170 MB and took 0.08 s warm, 0.5 s cold).
struct Regions {
  RunComponents found;
  std::vector<char> on_border;  // per component: one of its pixels is on the image's border
};

Regions regions(const cv::Mat& image, int connectivity, RunPixels pixels) {
  Regions regions{run_components(image, connectivity, pixels), {}};
  regions.on_border.assign(regions.found.count, 0);
  for (std::size_t k = 0; k < regions.found.runs.size(); ++k) {
    const RunComponents::Run& run = regions.found.runs[k];
    if (run.y == 0 || run.y == image.rows - 1 || run.x0 == 0 || run.x1 == image.cols)
      regions.on_border[regions.found.component[k]] = 1;
  }
  return regions;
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

int holes(const Regions& background) {
  int count = 0;
  for (const char border : background.on_border) count += !border;
  return count;
}

}  // namespace

ComponentCounts count_components(const cv::Mat& input, const cv::Mat& output) {
  if (input.type() != CV_8UC1 || output.type() != CV_8UC1 || input.size() != output.size())
    throw InvalidInput("count_components needs two 8-bit single-channel masks of one size");
  ComponentCounts counts;
  const RunComponents foreground = run_components(input, 4);
  counts.components_in = foreground.count;
  counts.components_removed = without(foreground, std::vector<char>(foreground.count, 1), output, RunPixels::NonZero);
  Regions background = regions(input, 8, RunPixels::Zero);
  counts.holes_in = holes(background);
  for (char& border : background.on_border) border = !border;  // now: is a hole
  counts.holes_filled = without(background.found, background.on_border, output, RunPixels::Zero);
  counts.components_out = run_components(output, 4).count;
  counts.holes_out = holes(regions(output, 8, RunPixels::Zero));
  return counts;
}

}  // namespace curvesmooth
