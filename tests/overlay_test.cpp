// draw_overlay: where a contour point lands on the image.
#include <curvesmooth/curvesmooth.hpp>

#include "support/test_support.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

using namespace curvesmooth;
using namespace curvesmooth::test;

TEST_CASE("the overlay puts a contour point (x, y) at OpenCV's (x - 0.5, y - 0.5)", "[render][overlay]") {
  const cv::Mat black(32, 32, CV_8UC1, cv::Scalar(0));
  // The pixel edge x = 10 lies between columns 9 and 10: an anti-aliased line there lights both equally.
  const Contour square{{{10, 8}, {22, 8}, {22, 24}, {10, 24}}, false, -1};
  OverlayStyle style;
  style.smoothed_colour = cv::Scalar(0, 255, 0);
  const cv::Mat overlay = draw_overlay(black, {}, {square}, style);
  REQUIRE(overlay.type() == CV_8UC3);
  REQUIRE(overlay.size() == black.size());
  const auto green = [&](int row, int column) { return static_cast<int>(overlay.at<cv::Vec3b>(row, column)[1]); };
  CHECK(green(16, 9) > 60);
  CHECK(std::abs(green(16, 9) - green(16, 10)) <= 8);
  CHECK(green(16, 8) < 10);
  CHECK(green(16, 11) < 10);
  CHECK(green(16, 16) == 0);
  // Both curves are drawn, each in its colour; 16-bit grey is scaled to 8 bit.
  cv::Mat grey16(32, 32, CV_16UC1, cv::Scalar(1000));
  grey16(cv::Rect(0, 0, 16, 32)).setTo(cv::Scalar(3000));
  const Contour other{{{4, 4}, {8, 4}, {8, 8}, {4, 8}}, false, -1};
  const cv::Mat both = draw_overlay(grey16, {other}, {square});
  const cv::Vec3b input_pixel = both.at<cv::Vec3b>(6, 3);  // on the left edge x = 4 of `other`
  CHECK(input_pixel[2] > input_pixel[0]);                  // orange-red: red over blue
  CHECK(both.at<cv::Vec3b>(2, 2) == cv::Vec3b(255, 255, 255));
  CHECK(both.at<cv::Vec3b>(2, 30) == cv::Vec3b(0, 0, 0));
  OverlayStyle big;
  big.scale = 3;
  CHECK(draw_overlay(black, {}, {square}, big).size() == cv::Size(96, 96));
  CHECK_THROWS_AS(draw_overlay(cv::Mat(), {}, {}), InvalidInput);
}
