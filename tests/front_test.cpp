// The sign of psi0 and the boundary round trip, end to end from files: mask_contours, rasterize, smooth.
#include "front/mask_boundary.hpp"
#include "level_set/signed_distance.hpp"

#include <curvesmooth/curvesmooth.hpp>

#include "support/test_support.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>

using namespace curvesmooth;
using namespace curvesmooth::test;

namespace {

const std::string kSamples = CURVESMOOTH_SAMPLES_DIR;

}  // namespace

TEST_CASE("real masks from files round-trip exactly: psi0 is negative at exactly the foreground pixel centres",
          "[front][sign][end-to-end]") {
  for (const char* name :
       {"cellmigration_voronoi_otsu_t00.png", "bbbc039_crop.png", "skimage_horse.png", "noisy_shape.png"}) {
    INFO(name);
    const cv::Mat image = cv::imread(kSamples + "/" + name, cv::IMREAD_UNCHANGED);
    REQUIRE(!image.empty());
    const cv::Mat mask = threshold_image(image);
    REQUIRE(cv::countNonZero(mask) > 0);
    // Public API: the contours' even-odd raster is the mask.
    const std::vector<Contour> contours = mask_contours(mask);
    CHECK(mismatches(rasterize(contours, mask.size()), mask) == 0);
    // psi0 as the solver builds it (normalized units), evaluated at every pixel centre.
    const double pixel = 1.0 / std::max(mask.cols, mask.rows);
    const SignedDistance psi0(scaled(mask_boundary(mask), pixel));
    std::vector<Vec2> centres;
    for (int r = 0; r < mask.rows; ++r)
      for (int c = 0; c < mask.cols; ++c) centres.push_back({(c + 0.5) * pixel, (r + 0.5) * pixel});
    const std::vector<double> value = psi0.evaluate(centres);
    cv::Mat sign(mask.size(), CV_8UC1);
    for (int r = 0; r < mask.rows; ++r)
      for (int c = 0; c < mask.cols; ++c) sign.at<unsigned char>(r, c) = value[r * mask.cols + c] < 0 ? 255 : 0;
    CHECK(mismatches(sign, mask) == 0);
  }
}

TEST_CASE("mask_contours nests holes and islands and round-trips 1x1, border and random masks", "[front][boundary]") {
  cv::Mat nested(12, 12, CV_8UC1, cv::Scalar(0));
  cv::rectangle(nested, cv::Rect(1, 1, 10, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(nested, cv::Rect(3, 3, 6, 6), cv::Scalar(0), cv::FILLED);
  cv::rectangle(nested, cv::Rect(5, 5, 2, 2), cv::Scalar(255), cv::FILLED);
  const std::vector<Contour> contours = mask_contours(nested);
  REQUIRE(contours.size() == 3);
  int outer = -1, hole = -1, island = -1;
  for (int k = 0; k < 3; ++k) {
    const double area = std::abs(signed_area(contours[k].points));
    if (area == 100) outer = k;
    if (area == 36) hole = k;
    if (area == 4) island = k;
  }
  REQUIRE((outer >= 0 && hole >= 0 && island >= 0));
  CHECK(contours[hole].hole);
  CHECK(contours[hole].parent == outer);
  CHECK(!contours[island].hole);
  CHECK(contours[island].parent == hole);
  CHECK(validity_problem(contours).empty());

  CHECK(mismatches(rasterize(mask_contours(cv::Mat(1, 1, CV_8UC1, cv::Scalar(255))), {1, 1}),
                   cv::Mat(1, 1, CV_8UC1, cv::Scalar(255))) == 0);
  for (int trial = 0; trial < 10; ++trial) {
    cv::Mat noise(23, 31, CV_16UC1);
    cv::RNG(5 + trial).fill(noise, cv::RNG::UNIFORM, 0, 4);  // seeded: the same masks on every run
    const cv::Mat mask = noise > 1;  // touches the border everywhere, diagonal contacts everywhere
    INFO("trial " << trial);
    CHECK(mismatches(rasterize(mask_contours(noise > 1), mask.size()), mask) == 0);
  }
  CHECK_THROWS_AS(mask_contours(cv::Mat()), InvalidInput);
  CHECK_THROWS_AS(rasterize({}, {0, 3}), InvalidInput);
}

TEST_CASE("the smoothed mask and the smoothed contours agree at every pixel centre", "[front][smooth][sign]") {
  // Both come from the same P1 phi: the mask from its sign at pixel centres, the contours from its
  // exact zero set, so the even-odd raster of the contours is the mask.
  const cv::Mat image = cv::imread(kSamples + "/cellmigration_voronoi_otsu_t00.png", cv::IMREAD_UNCHANGED);
  REQUIRE(!image.empty());
  Options options;
  options.mesh = MeshMode::Uniform;
  options.h = 1.0 / 64.0;
  const Result result = smooth(threshold_image(image), options);
  REQUIRE(!result.contours.empty());
  CHECK(mismatches(rasterize(result.contours, result.mask.size()), result.mask) == 0);
  CHECK(validity_problem(result.contours).empty());
}
