#include "component_counts.hpp"

#include <opencv2/imgproc.hpp>

#include <vector>

namespace curvesmooth::cli {

namespace {

// Labels of the components of `region` (0 = not in it), with `connectivity`; the number of labels + 1.
int components(const cv::Mat& region, int connectivity, cv::Mat& labels) {
  return cv::connectedComponents(region, labels, connectivity, CV_32S);
}

// Which labels touch the image's border.
std::vector<char> on_border(const cv::Mat& labels, int count) {
  std::vector<char> border(count, 0);
  for (int c = 0; c < labels.cols; ++c) border[labels.at<int>(0, c)] = border[labels.at<int>(labels.rows - 1, c)] = 1;
  for (int r = 0; r < labels.rows; ++r) border[labels.at<int>(r, 0)] = border[labels.at<int>(r, labels.cols - 1)] = 1;
  return border;
}

// How many labels (1 .. count - 1, `counted` ones) have no pixel where `kept` is non-zero.
int without(const cv::Mat& labels, int count, const std::vector<char>& counted, const cv::Mat& kept) {
  std::vector<char> seen(count, 0);
  for (int r = 0; r < labels.rows; ++r) {
    const int* label = labels.ptr<int>(r);
    const unsigned char* keep = kept.ptr<unsigned char>(r);
    for (int c = 0; c < labels.cols; ++c)
      if (keep[c]) seen[label[c]] = 1;
  }
  int missing = 0;
  for (int k = 1; k < count; ++k) missing += counted[k] && !seen[k];
  return missing;
}

}  // namespace

ComponentCounts count_components(const cv::Mat& input, const cv::Mat& output) {
  ComponentCounts counts;
  const cv::Mat in = input != 0, out = output != 0;
  const cv::Mat in_background = input == 0, out_background = output == 0;
  cv::Mat labels;
  const int foreground = components(in, 4, labels);
  counts.components_in = foreground - 1;
  counts.components_removed = without(labels, foreground, std::vector<char>(foreground, 1), out);
  const int background = components(in_background, 8, labels);
  std::vector<char> hole = on_border(labels, background);
  for (char& h : hole) h = !h;
  for (int k = 1; k < background; ++k) counts.holes_in += hole[k];
  counts.holes_filled = without(labels, background, hole, out_background);
  counts.components_out = components(out, 4, labels) - 1;
  const int background_out = components(out_background, 8, labels);
  const std::vector<char> border_out = on_border(labels, background_out);
  for (int k = 1; k < background_out; ++k) counts.holes_out += !border_out[k];
  return counts;
}

}  // namespace curvesmooth::cli
