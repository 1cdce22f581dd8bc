#include "front/isolated_specks.hpp"

#include <curvesmooth/contours.hpp>
#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

using namespace curvesmooth;

namespace {

constexpr double kRadius = 4.0;  // px

// A disk of radius 30 px at (60, 60) in a 200 x 120 mask, and a square speck of `side` px with its top-left
// corner at (x, y).
cv::Mat disk_and_speck(int side, int x, int y) {
  cv::Mat mask(120, 200, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {60, 60}, 30, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(x, y, side, side)).setTo(255);
  return mask;
}

int pixels_in(const cv::Mat& mask, const cv::Rect& box) { return cv::countNonZero(mask(box)); }

}  // namespace

TEST_CASE("an isolated speck below the critical disk is cleared, a larger or a nearer one is not", "[specks]") {
  // The critical disk's area is pi R^2 = 50.3 px^2: a 7 x 7 speck (49 px) goes, an 8 x 8 one (64 px) stays.
  cv::Mat small = disk_and_speck(7, 150, 56);
  CHECK(clear_isolated_specks(small, kRadius, PixelMap()).components == 1);
  CHECK(pixels_in(small, cv::Rect(140, 40, 30, 40)) == 0);
  CHECK(pixels_in(small, cv::Rect(30, 30, 61, 61)) > 2800);  // the disk is kept
  cv::Mat large = disk_and_speck(8, 150, 56);
  CHECK(clear_isolated_specks(large, kRadius, PixelMap()).components == 0);
  // Within 2 R of the disk (its edge at x = 90, the speck from x = 96: 5 px between the squares): a minimizer may
  // join them, so the speck is not certified.
  cv::Mat near = disk_and_speck(7, 96, 56);
  CHECK(clear_isolated_specks(near, kRadius, PixelMap()).components == 0);
  // 10 px apart (more than 2 R = 8 px): isolated.
  cv::Mat apart = disk_and_speck(7, 101, 56);
  CHECK(clear_isolated_specks(apart, kRadius, PixelMap()).components == 1);
}

TEST_CASE("near the border a speck is cleared only below a quarter of the critical disk", "[specks]") {
  // Perimeter along the image's side is free: a quarter disk at a corner has Per = sqrt(pi A), so only
  // A < pi R^2 / 4 = 12.6 px^2 is certified there.
  cv::Mat corner = disk_and_speck(4, 196, 0);  // 16 px: kept
  CHECK(clear_isolated_specks(corner, kRadius, PixelMap()).components == 0);
  cv::Mat tiny = disk_and_speck(3, 197, 0);  // 9 px: cleared
  CHECK(clear_isolated_specks(tiny, kRadius, PixelMap()).components == 1);
}

TEST_CASE("a lambda floor near a speck shrinks its critical disk", "[specks]") {
  // A floor of lambda 2 / 2 px (a thin part kept at R 2 px) near the speck: critical area pi 2^2 = 12.6 px^2.
  cv::Mat mask = disk_and_speck(7, 150, 56);
  PixelMap floor;  // over the pixels (140, 50) to (143, 53) only
  floor.value = cv::Mat(4, 4, CV_32FC1, cv::Scalar(1.0f));
  floor.origin = cv::Point(140, 50);
  floor.image = mask.size();
  floor.pixel = 1.0;
  CHECK(clear_isolated_specks(mask, kRadius, floor).components == 0);
}

TEST_CASE("a small hole deep inside is filled, one near the outside is not", "[specks]") {
  cv::Mat mask(120, 200, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(20, 20, 160, 80)).setTo(255);
  mask(cv::Rect(60, 55, 6, 6)).setTo(0);   // 36 px, 35 px from the outside: filled
  mask(cv::Rect(24, 55, 6, 6)).setTo(0);   // 4 px from the outside: kept
  mask(cv::Rect(120, 50, 9, 9)).setTo(0);  // 81 px: above the critical disk, kept
  const ClearedSpecks cleared = clear_isolated_specks(mask, kRadius, PixelMap());
  CHECK(cleared.holes == 1);
  CHECK(cleared.components == 0);
  CHECK(pixels_in(mask, cv::Rect(60, 55, 6, 6)) == 36);
  CHECK(pixels_in(mask, cv::Rect(24, 55, 6, 6)) == 0);
  CHECK(pixels_in(mask, cv::Rect(120, 50, 9, 9)) == 0);
}

TEST_CASE("the paper's model, solved on the mask with the speck, removes what the rule clears", "[specks][model]") {
  // The certificate is about every minimizer of the continuum problem; the product's discrete solve of the
  // paper's model (which does not clear specks) must agree: nothing of the speck or around it survives, for
  // a speck at the critical disk's edge (7 x 7 = 49 px against 50.3) and 10 px from the disk.
  const cv::Mat mask = disk_and_speck(7, 101, 56);
  cv::Mat cleared = mask.clone();
  REQUIRE(clear_isolated_specks(cleared, kRadius, PixelMap()).components == 1);
  Options options;
  options.model = Model::Paper;
  options.radius_px = kRadius;
  options.gap_tol = 1e-7;
  const Result result = smooth(mask, options);
  CHECK(pixels_in(result.mask, cv::Rect(96, 46, 20, 26)) == 0);
  CHECK(pixels_in(result.mask, cv::Rect(30, 30, 61, 61)) > 2800);
}

TEST_CASE("near the border a strip across a narrow image, or most of a small one, is not cleared", "[specks]") {
  // A 10 x 20 block at the end of a 200 x 20 image at R 16 px: 200 px is below the quarter disk (201), but the
  // minimizer keeps it: its perimeter in the image is 20 (one side), against lambda 200 = 25 to remove it. In a
  // rectangle the bound is min(pi r^2 / 4, r h / 2) = min(201, 160).
  cv::Mat strip(20, 200, CV_8UC1, cv::Scalar(0));
  strip(cv::Rect(0, 0, 10, 20)).setTo(255);
  CHECK(clear_isolated_specks(strip, 16.0, PixelMap()).components == 0);
  CHECK(cv::countNonZero(strip) == 200);
  // A 90 x 90 square in a 100 x 100 image at R 200 px: filling the whole image costs 19 (lambda times the
  // background), clearing 81: a minimizer may hold more than half the image, where no perimeter bound holds.
  cv::Mat square(100, 100, CV_8UC1, cv::Scalar(0));
  square(cv::Rect(5, 5, 90, 90)).setTo(255);
  CHECK(clear_isolated_specks(square, 200.0, PixelMap()).components == 0);
}

TEST_CASE("smooth() reports the specks it cleared; the paper's model and corner keeping clear none", "[specks][stats]") {
  const cv::Mat mask = disk_and_speck(5, 150, 56);  // 25 px, 60 px from the disk
  Options options;
  options.radius_px = kRadius;
  const Result result = smooth(mask, options);
  CHECK(result.report.specks_cleared == 1);
  CHECK(nlohmann::json::parse(stats_to_json(result))["specks_cleared"] == 1);
  CHECK(pixels_in(result.mask, cv::Rect(140, 40, 30, 40)) == 0);
  Options paper = options;
  paper.model = Model::Paper;
  CHECK(smooth(mask, paper).report.specks_cleared == 0);
  Options corners = options;
  corners.corners = true;
  CHECK(smooth(mask, corners).report.specks_cleared == 0);
}

TEST_CASE("smooth_contours() clears nothing and reports nothing cleared: its data are the curves", "[specks][stats]") {
  // The curves' raster is read for thin parts only; it was run through the speck rule too, and the report said
  // 1 speck cleared where the curves had been solved as given.
  const std::vector<Ring> rings{{{30, 30}, {90, 30}, {90, 90}, {30, 90}}, {{150, 56}, {155, 56}, {155, 61}, {150, 61}}};
  Options options;
  options.radius_px = kRadius;
  const Result result = smooth_contours(rings, 200, 120, options);
  CHECK(result.report.specks_cleared == 0);
  CHECK(pixels_in(result.mask, cv::Rect(140, 40, 30, 40)) == 0);  // the solve removes the small square itself
}

TEST_CASE("isolation reads the distance rounded to float, as OpenCV's precise transform gave it", "[specks]") {
  // Two one-pixel specks sqrt(10) px apart, and a radius where float(sqrt 10) - sqrt 2 = 1.74806414 is above 2 R
  // but sqrt(10) - sqrt 2 = 1.74806410 in doubles is not: both isolated, both cleared (as before the integer
  // transform replaced OpenCV's).
  cv::Mat mask(40, 40, CV_8UC1, cv::Scalar(0));
  mask.at<unsigned char>(20, 20) = 255;
  mask.at<unsigned char>(21, 23) = 255;
  const double radius_px = 0.87403206;
  REQUIRE(double(float(std::sqrt(10.0))) - std::sqrt(2.0) > 2.0 * radius_px);
  REQUIRE(!(std::sqrt(10.0) - std::sqrt(2.0) > 2.0 * radius_px));
  const ClearedSpecks cleared = clear_isolated_specks(mask, radius_px, PixelMap());
  CHECK(cleared.components == 2);
  CHECK(cv::countNonZero(mask) == 0);
}
