#include "front/mask_boundary.hpp"
#include "geometry/rings.hpp"
#include "level_set/signed_distance.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>


using namespace curvesmooth;

namespace {
// Every pixel centre's sign under the even-odd rule must equal the mask (SPEC.md section 4).
void check_round_trip(const cv::Mat& mask) {
  const std::vector<Polyline> rings = mask_boundary(mask);
  const EvenOddRule rule(rings);
  int mismatches = 0;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (rule.inside({c + 0.5, r + 0.5}) != (mask.at<unsigned char>(r, c) != 0)) ++mismatches;
  CHECK(mismatches == 0);
}
}  // namespace

TEST_CASE("a single pixel gives one positive unit square", "[front][boundary]") {
  cv::Mat mask(5, 5, CV_8UC1, cv::Scalar(0));
  mask.at<unsigned char>(2, 3) = 255;
  const std::vector<Polyline> rings = mask_boundary(mask);
  REQUIRE(rings.size() == 1);
  CHECK(rings[0].size() == 4);
  CHECK(twice_signed_area(rings[0]) == Approx(2.0));
}

TEST_CASE("a ring with a hole gives an outer ring and a negative hole", "[front][boundary]") {
  cv::Mat mask(10, 10, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(2, 2, 6, 6), cv::Scalar(255), cv::FILLED);
  mask.at<unsigned char>(4, 4) = 0;
  const std::vector<Polyline> rings = mask_boundary(mask);
  REQUIRE(rings.size() == 2);
  double areas[2] = {twice_signed_area(rings[0]) / 2, twice_signed_area(rings[1]) / 2};
  std::sort(areas, areas + 2);
  CHECK(areas[0] == Approx(-1.0));
  CHECK(areas[1] == Approx(36.0));
  check_round_trip(mask);
}

TEST_CASE("diagonal neighbours become two rings touching at a corner", "[front][boundary]") {
  cv::Mat mask(4, 4, CV_8UC1, cv::Scalar(0));
  mask.at<unsigned char>(1, 1) = 255;
  mask.at<unsigned char>(2, 2) = 255;
  const std::vector<Polyline> rings = mask_boundary(mask);
  CHECK(rings.size() == 2);
  check_round_trip(mask);
}

TEST_CASE("random masks round-trip exactly through their boundary rings", "[front][boundary][sign]") {
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat noise(37, 53, CV_8UC1);
    cv::RNG(11 + trial).fill(noise, cv::RNG::UNIFORM, 0, 256);  // seeded: the same masks on every run
    cv::Mat mask = noise > 128;  // salt and pepper, foreground touching the border
    INFO("trial " << trial);
    check_round_trip(mask);
  }
}
