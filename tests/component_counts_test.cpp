#include <curvesmooth/component_counts.hpp>
#include <curvesmooth/errors.hpp>

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <vector>

using curvesmooth::ComponentCounts;
using curvesmooth::count_components;

namespace {

// The counts from OpenCV's label images, as the command line counted before it counted by runs.
struct Labelled {
  cv::Mat labels;
  int count = 0;  // labels + 1 (label 0 is the other pixels)
};

Labelled labelled(const cv::Mat& region, int connectivity) {
  Labelled l;
  l.count = cv::connectedComponents(region, l.labels, connectivity, CV_32S);
  return l;
}

std::vector<char> touching_border(const Labelled& l) {
  std::vector<char> border(l.count, 0);
  for (int c = 0; c < l.labels.cols; ++c) border[l.labels.at<int>(0, c)] = border[l.labels.at<int>(l.labels.rows - 1, c)] = 1;
  for (int r = 0; r < l.labels.rows; ++r) border[l.labels.at<int>(r, 0)] = border[l.labels.at<int>(r, l.labels.cols - 1)] = 1;
  return border;
}

int labels_without(const Labelled& l, const std::vector<char>& counted, const cv::Mat& kept) {
  std::vector<char> seen(l.count, 0);
  for (int r = 0; r < l.labels.rows; ++r)
    for (int c = 0; c < l.labels.cols; ++c)
      if (kept.at<unsigned char>(r, c)) seen[l.labels.at<int>(r, c)] = 1;
  int missing = 0;
  for (int k = 1; k < l.count; ++k) missing += counted[k] && !seen[k];
  return missing;
}

ComponentCounts reference_counts(const cv::Mat& input, const cv::Mat& output) {
  ComponentCounts counts;
  const Labelled foreground = labelled(input != 0, 4);
  counts.components_in = foreground.count - 1;
  counts.components_removed = labels_without(foreground, std::vector<char>(foreground.count, 1), output != 0);
  const Labelled background = labelled(input == 0, 8);
  std::vector<char> hole = touching_border(background);
  for (char& h : hole) h = !h;
  for (int k = 1; k < background.count; ++k) counts.holes_in += hole[k];
  counts.holes_filled = labels_without(background, hole, output == 0);
  counts.components_out = labelled(output != 0, 4).count - 1;
  const Labelled background_out = labelled(output == 0, 8);
  const std::vector<char> border_out = touching_border(background_out);
  for (int k = 1; k < background_out.count; ++k) counts.holes_out += !border_out[k];
  return counts;
}

cv::Mat random_mask(cv::RNG& rng, cv::Size size, double density) {
  cv::Mat noise(size, CV_32FC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat mask = noise < density;
  mask.setTo(7, mask);  // any non-zero value is foreground
  return mask;
}

}  // namespace

TEST_CASE("count_components by runs gives OpenCV's label counts", "[front][components]") {
  cv::RNG rng(20261224);
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Size size(1 + rng.uniform(0, 70), 1 + rng.uniform(0, 50));  // 1-pixel rows and columns too
    const cv::Mat input = random_mask(rng, size, rng.uniform(0.2, 0.8));
    cv::Mat output = input.clone();
    // The output: the input with some pixels flipped, a blurred copy or an unrelated mask.
    if (trial % 3 == 1) cv::medianBlur(input, output, 3);
    if (trial % 3 == 2) output = random_mask(rng, size, 0.5);
    const ComponentCounts runs = count_components(input, output), labels = reference_counts(input, output);
    INFO("trial " << trial << ", " << size.width << " x " << size.height);
    CHECK(runs.components_in == labels.components_in);
    CHECK(runs.holes_in == labels.holes_in);
    CHECK(runs.components_out == labels.components_out);
    CHECK(runs.holes_out == labels.holes_out);
    CHECK(runs.components_removed == labels.components_removed);
    CHECK(runs.holes_filled == labels.holes_filled);
  }
  SECTION("masks of two sizes or types are refused") {
    const cv::Mat mask(8, 8, CV_8UC1, cv::Scalar(0));
    CHECK_THROWS_AS(count_components(mask, cv::Mat(8, 9, CV_8UC1, cv::Scalar(0))), curvesmooth::InvalidInput);
    CHECK_THROWS_AS(count_components(mask, cv::Mat(8, 8, CV_16UC1, cv::Scalar(0))), curvesmooth::InvalidInput);
  }
  SECTION("a ring: one component, one hole, filled when the output is solid") {
    cv::Mat input(9, 9, CV_8UC1, cv::Scalar(0)), output(9, 9, CV_8UC1, cv::Scalar(0));
    cv::rectangle(input, cv::Rect(2, 2, 5, 5), cv::Scalar(255), 1);
    cv::rectangle(output, cv::Rect(2, 2, 5, 5), cv::Scalar(255), cv::FILLED);
    const ComponentCounts counts = count_components(input, output);
    CHECK(counts.components_in == 1);
    CHECK(counts.holes_in == 1);
    CHECK(counts.holes_filled == 1);
    CHECK(counts.components_removed == 0);
    CHECK(counts.holes_out == 0);
  }
}
