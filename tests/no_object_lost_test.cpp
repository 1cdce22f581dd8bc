// Issue 13: a component of the data may vanish only because the model removes it (below the critical size),
// never because the first mesh did not see it; and the result must not depend on the image's orientation.
#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

using namespace curvesmooth;

namespace {

// Eight squares of `side` px on an empty size x size image, in two rows of four, moved by (dx, dy) px.
cv::Mat squares(int size, int side, double dx, double dy) {
  cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
  for (int row = 0; row < 2; ++row)
    for (int column = 0; column < 4; ++column) {
      const int x = static_cast<int>(std::lround(size * (0.12 + 0.22 * column) + dx));
      const int y = static_cast<int>(std::lround(size * (0.23 + 0.50 * row) + dy));
      mask(cv::Rect(x, y, side, side)).setTo(255);
    }
  return mask;
}

int components(const cv::Mat& mask) {
  cv::Mat labels;
  return cv::connectedComponents(mask, labels, 8) - 1;
}

}  // namespace

TEST_CASE("small objects survive at every image size, wherever they sit", "[adaptive][objects][slow]") {
  // Radius 4 px keeps a disk of diameter over 8 px; a 16 px square is twice that. The first mesh has size
  // 1/32 of the longer side (16 to 128 px here): the squares are moved by fractions of it.
  for (const int size : {512, 1024, 2048, 4096}) {
    const double h0_px = size / 32.0;
    for (const double shift : {0.0, 0.37, 0.71}) {
      INFO(size << " px, moved by " << shift << " of the first mesh size");
      const Result result = smooth(squares(size, 16, shift * h0_px, 0.5 * shift * h0_px));
      CHECK(components(result.mask) == 8);
    }
  }
}

TEST_CASE("squares below the critical size vanish and squares above it stay, at every image size", "[adaptive][objects]") {
  // The paper's model: a square of side a is kept when lambda a > 2 + sqrt(pi) (compare its energy, rounded by
  // arcs of radius 1/lambda, 4a - (4 - pi) / lambda, with lambda a^2 for removing it), so at radius R px,
  // lambda = 2 / (R p), the critical side is (2 + sqrt(pi)) R / 2 = 7.5 px for R = 4. Sides 5 and 11 px are
  // 0.66 and 1.46 times that, far from the edge of the discrete problem.
  Options options;
  options.model = Model::Paper;
  options.radius_px = 4.0;
  for (const int size : {512, 1024, 2048, 4096}) {
    INFO(size << " px");
    CHECK(components(smooth(squares(size, 11, 3.3, 1.7), options).mask) == 8);
    CHECK(components(smooth(squares(size, 5, 3.3, 1.7), options).mask) == 0);
  }
}

TEST_CASE("a mask and its transpose give transposed results", "[adaptive][symmetry]") {
  // A 40 px run in a one-pixel-high image, and a shape with a hole and a speck in a 90 x 60 image.
  cv::Mat line(1, 100, CV_8UC1, cv::Scalar(0));
  line(cv::Rect(30, 0, 40, 1)).setTo(255);
  cv::Mat shape(60, 90, CV_8UC1, cv::Scalar(0));
  cv::ellipse(shape, {40, 30}, {28, 18}, 20.0, 0.0, 360.0, cv::Scalar(255), cv::FILLED);
  cv::circle(shape, {42, 28}, 6, cv::Scalar(0), cv::FILLED);
  cv::rectangle(shape, cv::Rect(78, 50, 3, 3), cv::Scalar(255), cv::FILLED);
  for (const cv::Mat& mask : {line, shape}) {
    INFO(mask.cols << " x " << mask.rows);
    const Result direct = smooth(mask);
    const Result transposed = smooth(mask.t());
    CHECK(cv::countNonZero(direct.mask) > 0);
    cv::Mat back = transposed.mask.t(), difference;
    cv::compare(direct.mask, back, difference, cv::CMP_NE);
    CHECK(cv::countNonZero(difference) == 0);
  }
}
