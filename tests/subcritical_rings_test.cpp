#include "geometry/subcritical_rings.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

using namespace curvesmooth;

namespace {
Contour square(double x, double y, double side, bool hole, int parent) {
  Ring ring{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
  if (hole) std::reverse(ring.begin(), ring.end());
  return Contour{ring, hole, parent};
}
}  // namespace

TEST_CASE("rings below the critical disk's area go, with their pixels and their children", "[rings][analytic]") {
  // Critical radius 4 px: the disk bound is pi * 16 = 50.3 px^2, a quarter of it at the border.
  cv::Mat mask(64, 64, CV_8UC1, cv::Scalar(0));
  std::vector<Contour> contours{
      square(10, 10, 30, false, -1),  // 900 px^2: stays
      square(20, 20, 5, true, 0),     // a 25 px^2 hole: goes, and its pixels become foreground
      square(50, 50, 6, false, -1),   // 36 px^2 inside the image: goes
      square(0, 50, 5, false, -1),    // 25 px^2 on the border, above the quarter bound 12.6: stays
  };
  cv::rectangle(mask, cv::Rect(10, 10, 30, 30), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(20, 20, 5, 5), cv::Scalar(0), cv::FILLED);
  cv::rectangle(mask, cv::Rect(50, 50, 6, 6), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(0, 50, 5, 5), cv::Scalar(255), cv::FILLED);
  drop_subcritical_rings(contours, mask, 4.0);
  REQUIRE(contours.size() == 2);
  CHECK(contours[0].points[0].x == 10.0);
  CHECK(contours[1].points[0].x == 0.0);
  CHECK(contours[1].parent == -1);
  CHECK(cv::countNonZero(mask) == 900 + 25);  // the hole filled, the small square cleared
}

TEST_CASE("on the border of a narrow image a strip across it is not below the critical disk", "[rings][analytic]") {
  // A 10 x 20 ring at the end of a 200 x 20 image, critical radius 16 px: 200 px^2 is below the quarter disk (201),
  // but its perimeter in the image is 20 against lambda 200 = 25 for removing it: the minimizer keeps it. The
  // bound along the border is min(pi r^2 / 4, r h / 2) = 160.
  const Polyline strip{{0, 0}, {10, 0}, {10, 20}, {0, 20}};
  CHECK_FALSE(is_subcritical(strip, 200, 20, 16.0));
  const Polyline smaller{{0, 0}, {7, 0}, {7, 20}, {0, 20}};  // 140 px^2 < 160: goes
  CHECK(is_subcritical(smaller, 200, 20, 16.0));
  // More than half the image: never (the whole image has no perimeter).
  const Polyline most{{0, 0}, {9, 0}, {9, 10}, {0, 10}};
  CHECK_FALSE(is_subcritical(most, 10, 10, 100.0));
}

TEST_CASE("no smoothed component or hole is smaller than the critical disk", "[rings][analytic][flow]") {
  // Specks and pinholes of radius 1 to 3 px around the critical radius R = 4 px.
  cv::Mat mask(256, 256, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {128, 128}, 80, cv::Scalar(255), cv::FILLED);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> position(8, 248), radius(1, 3);
  for (int k = 0; k < 30; ++k) cv::circle(mask, {position(random), position(random)}, radius(random), cv::Scalar(255), cv::FILLED);
  for (int k = 0; k < 30; ++k) cv::circle(mask, {position(random), position(random)}, radius(random), cv::Scalar(0), cv::FILLED);
  Options options;
  options.radius_px = 4.0;
  const Result result = smooth(mask, options);
  for (const Contour& c : result.contours) CHECK(std::abs(signed_area(c.points)) >= M_PI * 16.0 / 4.0);
  int outer = 0;
  for (const Contour& c : result.contours) outer += c.hole ? 0 : 1;
  CHECK(outer >= 1);
}
