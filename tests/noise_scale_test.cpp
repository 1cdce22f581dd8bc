#include "front/data_mask.hpp"
#include "front/noise_scale.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

using namespace curvesmooth;

namespace {

// A disk of radius r (px) at the centre of a size x size image whose boundary wiggles by amplitude a with
// `waves` periods around it.
cv::Mat wiggly_disk(int size, double r, double a, int waves) {
  cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> outline;
  for (int k = 0; k < 2000; ++k) {
    const double t = 2.0 * M_PI * k / 2000.0, radius = r + a * std::sin(waves * t);
    outline.emplace_back(static_cast<int>(std::lround(size / 2.0 + radius * std::cos(t))),
                         static_cast<int>(std::lround(size / 2.0 + radius * std::sin(t))));
  }
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255));
  return mask;
}

// A cross of two bands 10 px wide and 200 px long: one long object (its area is 50 disks of its inscribed radius).
cv::Mat cross() {
  cv::Mat mask(256, 256, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(28, 123, 200, 10)).setTo(255);
  mask(cv::Rect(123, 28, 10, 200)).setTo(255);
  return mask;
}

}  // namespace

TEST_CASE("a clean disk reads no noise: the quadratic fit is exact on circles, the radius is the floor",
          "[noise]") {
  // Radius 20 px: a Gaussian along the ring would shrink it by sigma^2 / 2r and read that as wiggle.
  for (const double r : {20.0, 80.0}) {
    const NoiseScale noise = estimate_noise_scale(wiggly_disk(256, r, 0.0, 1));
    INFO("r = " << r);
    CHECK(noise.boundary_px < 0.1);  // at the digitization floor
    CHECK(noise.speck_px == 0.0);
    CHECK(noise.radius_px == NoiseScaleSettings{}.min_radius_px);
  }
}

TEST_CASE("the boundary term grows with the wiggle's amplitude", "[noise]") {
  // 60 waves on a 70 px disk: a period of 7 px, about the fit's window. Amplitude 1 and 2 px.
  const NoiseScale small = estimate_noise_scale(wiggly_disk(256, 70.0, 1.0, 60));
  const NoiseScale large = estimate_noise_scale(wiggly_disk(256, 70.0, 2.0, 60));
  CHECK(small.boundary_px > 0.5);  // a sine of amplitude a is |a sin| from its mean: median 0.71 a
  CHECK(large.boundary_px > small.boundary_px + 0.2);  // less than double: the chain is longer on a wigglier ring,
                                                       // so the +-8 samples span less of a period
  CHECK(large.radius_px > small.radius_px);
  CHECK(large.radius_px == Approx(NoiseScaleSettings{}.boundary_factor * large.boundary_px));
}

TEST_CASE("specks set the radius when they are many and far smaller than the objects", "[noise]") {
  cv::Mat mask = wiggly_disk(256, 60.0, 0.0, 1);
  for (int k = 0; k < 12; ++k) cv::circle(mask, {12 + 20 * (k % 4), 12 + 232 * (k / 4 % 2)}, 2, cv::Scalar(255), cv::FILLED);
  for (int k = 0; k < 4; ++k) cv::circle(mask, {128 + 10 * k, 128}, 2, cv::Scalar(0), cv::FILLED);  // pinholes
  const NoiseScale noise = estimate_noise_scale(mask);
  CHECK(noise.speck_px == Approx(std::sqrt(5.0)));  // cv::circle of radius 2: its centre is sqrt(5) px from outside
  CHECK(noise.radius_px == Approx(NoiseScaleSettings{}.speck_factor * noise.speck_px));
}

TEST_CASE("objects of one size with a smaller one among them are not specks", "[noise]") {
  // 25 nuclei of radius 10 and one of radius 4: no gap with three regions below it.
  cv::Mat mask(256, 256, CV_8UC1, cv::Scalar(0));
  for (int k = 0; k < 25; ++k) cv::circle(mask, {25 + 50 * (k % 5), 25 + 50 * (k / 5)}, 10, cv::Scalar(255), cv::FILLED);
  cv::circle(mask, {240, 240}, 4, cv::Scalar(255), cv::FILLED);
  const NoiseScale noise = estimate_noise_scale(mask);
  CHECK(noise.speck_px == 0.0);
  CHECK(noise.radius_px < 4.0);  // the boundary term only (the fit is not exact on rings this small)
  Options options;
  options.radius_auto = true;
  const Result result = smooth(mask, options);
  CHECK(result.report.radius_auto);
  // smooth() reads the mask seen at the pixel scale (sigma 1 px), as the estimate was measured
  const double read = estimate_noise_scale(data_mask(mask, 1.0)).radius_px;
  CHECK(result.report.lambda == Approx(2.0 / (read / 256.0)));
  CHECK(cv::countNonZero(result.mask(cv::Rect(234, 234, 12, 12))) > 30);  // the small nucleus stays
}

TEST_CASE("pieces that noise cut off a long object are not specks; the compact specks beside them are", "[noise]") {
  // Specks of radius 1, 2 and 3 (5, 13 and 29 px: no gap of 3 between them) and three bands 9 px wide, 40 to
  // 80 px long, as twigs cut off: long, so not specks, though their sizes fill the gap up to the object.
  cv::Mat mask = cross();
  for (int k = 0; k < 9; ++k) cv::circle(mask, {12 + 24 * (k % 3), 12 + 24 * (k / 3)}, 1 + k % 3, cv::Scalar(255), cv::FILLED);
  for (int k = 0; k < 3; ++k) mask(cv::Rect(150, 160 + 25 * k, 40 + 20 * k, 9)).setTo(255);
  // The largest speck's inscribed radius, measured on the radius-3 disk alone (the bands' is 5 px).
  cv::Mat disk(16, 16, CV_8UC1, cv::Scalar(0)), distance;
  cv::circle(disk, {8, 8}, 3, cv::Scalar(255), cv::FILLED);
  cv::distanceTransform(disk, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double inscribed = 0.0;
  cv::minMaxLoc(distance, nullptr, &inscribed);
  const NoiseScale noise = estimate_noise_scale(mask);
  CHECK(noise.speck_px == Approx(inscribed));
  CHECK(noise.radius_px == Approx(NoiseScaleSettings{}.speck_factor * inscribed));
}

TEST_CASE("objects beside a long object less than six times their size are not specks", "[noise]") {
  // 12 nuclei of radius 10 beside the cross (equivalent radius 35 px: 3.4 times theirs).
  cv::Mat mask = cross();
  const int rows[6] = {20, 50, 80, 170, 200, 230};  // clear of the cross's horizontal band (y 123 to 133)
  for (int k = 0; k < 12; ++k) cv::circle(mask, {20 + 40 * (k % 2), rows[k / 2]}, 10, cv::Scalar(255), cv::FILLED);
  CHECK(estimate_noise_scale(mask).speck_px == 0.0);
}

TEST_CASE("dots of one size far below a large region are objects, not specks: their median is too large", "[noise]") {
  // samples/opencv_pic1.png's pattern: seven dots of radius 6 px (inscribed about 6.3) in a large region, a gap of
  // 20 in equivalent radius below it. Noise specks are mostly a few pixels across; these are not.
  cv::Mat mask(256, 256, CV_8UC1, cv::Scalar(255));
  mask(cv::Rect(20, 20, 216, 120)).setTo(0);
  for (int k = 0; k < 7; ++k) cv::circle(mask, {40 + 28 * k, 80}, 6, cv::Scalar(255), cv::FILLED);
  const NoiseScale noise = estimate_noise_scale(mask);
  CHECK(noise.speck_px == 0.0);
  CHECK(noise.radius_px < 3.0);
  // The same layout with dots of radius 2 px: specks.
  mask(cv::Rect(20, 20, 216, 120)).setTo(0);
  for (int k = 0; k < 7; ++k) cv::circle(mask, {40 + 28 * k, 80}, 2, cv::Scalar(255), cv::FILLED);
  CHECK(estimate_noise_scale(mask).speck_px == Approx(std::sqrt(5.0)));
}
