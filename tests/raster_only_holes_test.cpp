#include "render/raster_only_holes.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

using namespace curvesmooth;

namespace {

Contour square(double x0, double y0, double x1, double y1, bool hole) {
  Contour c;
  c.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (hole) std::reverse(c.points.begin(), c.points.end());
  c.hole = hole;
  return c;
}

// The 20 px square (10, 10) - (30, 30) with a notch from its top side: a channel 0.2 px wide along x = 20, between
// pixel centres, down to the box (x0, y0) - (x1, y1), which the notch opens to the outside.
Contour notched_square(double x0, double y0, double x1, double y1) {
  Contour c;
  c.points = {{10, 10}, {19.9, 10}, {19.9, y0 + 0.5}, {x0, y0 + 0.5}, {x0, y1}, {x1, y1}, {x1, y0},
              {20.1, y0}, {20.1, 10}, {30, 10}, {30, 30}, {10, 30}};
  return c;
}

}  // namespace

// A 20 px square with one background pixel inside. Contours whose ring reaches that pixel through a channel
// narrower than a pixel, between pixel centres, say the background there joins the outside: the pixel is filled.
// With a hole ring around it the hole is the curve's own and stays; an enclosed region at or above the critical
// disk stays too.
TEST_CASE("a hole of the raster that no ring has is filled below the critical disk", "[output][subcritical]") {
  cv::Mat mask(40, 40, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(10, 10, 20, 20)).setTo(255);
  mask.at<unsigned char>(20, 20) = 0;
  const auto radius = [](double, double) { return 2.0; };  // critical disk 12.6 px
  SECTION("no ring around it: filled") {
    cv::Mat out = mask.clone();
    CHECK(fill_raster_only_holes(out, {notched_square(20, 20, 21, 21)}, radius) == 1);
    CHECK(out.at<unsigned char>(20, 20) == 255);
    CHECK(cv::countNonZero(out) == 400);
  }
  SECTION("inside a hole ring: kept") {
    cv::Mat out = mask.clone();
    CHECK(fill_raster_only_holes(out, {square(10, 10, 30, 30, false), square(19.6, 19.6, 21.4, 21.4, true)}, radius) == 0);
    CHECK(out.at<unsigned char>(20, 20) == 0);
  }
  SECTION("at the critical disk: kept") {
    cv::Mat out = mask.clone();
    out(cv::Rect(18, 18, 4, 4)).setTo(0);  // 16 px >= 12.6
    CHECK(fill_raster_only_holes(out, {notched_square(18, 18, 22, 22)}, radius) == 0);
    CHECK(cv::countNonZero(out) == 400 - 16);
  }
  SECTION("background open to the border is no hole") {
    cv::Mat out(40, 40, CV_8UC1, cv::Scalar(255));
    out.at<unsigned char>(0, 20) = 0;
    CHECK(fill_raster_only_holes(out, {}, radius) == 0);
    CHECK(out.at<unsigned char>(0, 20) == 0);
  }
}
