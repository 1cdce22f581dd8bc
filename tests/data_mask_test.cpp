#include "front/data_mask.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <omp.h>

#include <opencv2/imgproc.hpp>

using namespace curvesmooth;

TEST_CASE("the data blur leaves straight edges and the image border where they are", "[data][identity]") {
  // A vertical edge: the pixels either side have G * mask = 1/2 +- the same amount, so the threshold
  // at 1/2 returns the mask exactly. The mirrored border keeps the edge straight up to the image's edge
  // and keeps the quadrant's corner pixel (a background border would take it: Phi(0.5)^2 < 1/2).
  cv::Mat mask(40, 50, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, 23, 40)).setTo(255);
  CHECK(cv::countNonZero(data_mask(mask, 1.0) != mask) == 0);
  cv::Mat quadrant(40, 50, CV_8UC1, cv::Scalar(0));
  quadrant(cv::Rect(0, 0, 20, 15)).setTo(255);
  const cv::Mat smoothed = data_mask(quadrant, 1.0);
  CHECK(smoothed.at<unsigned char>(0, 0) == 255);
  CHECK(cv::countNonZero(smoothed != quadrant) == 1);  // only the inner corner (14, 19) is cut
  CHECK(smoothed.at<unsigned char>(14, 19) == 0);
}

TEST_CASE("the data blur closes one-pixel gaps and drops one-pixel lines", "[data]") {
  // At sigma 1 a line one pixel wide has G * mask = erf(1 / (2 sqrt 2)) = 0.38 on it: below 1/2.
  cv::Mat mask(30, 30, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(5, 5, 20, 8)).setTo(255);
  mask(cv::Rect(14, 5, 1, 8)).setTo(0);    // a one-pixel gap across the bar
  mask(cv::Rect(5, 20, 20, 1)).setTo(255);  // a one-pixel line
  const cv::Mat smoothed = data_mask(mask, 1.0);
  CHECK(smoothed.at<unsigned char>(9, 14) == 255);
  CHECK(cv::countNonZero(smoothed(cv::Rect(0, 17, 30, 7))) == 0);
  CHECK(cv::countNonZero(data_mask(mask, 0.0) != mask) == 0);  // sigma 0: the mask itself
}

TEST_CASE("the data sigma applied: capped at a quarter radius, none for the paper's model or corners", "[data]") {
  Options options;
  CHECK(data_sigma_applied(options, 4.0) == options.data_sigma_px);
  CHECK(data_sigma_applied(options, 2.0) == 0.5);
  options.corners = true;
  CHECK(data_sigma_applied(options, 4.0) == 0.0);
  options.corners = false;
  options.model = Model::Paper;
  CHECK(data_sigma_applied(options, 4.0) == 0.0);
}

// A bar 8 px wide cut every 3 px by a one-pixel gap: fragments 2 px thin. TV-L1 at radius 4 px removes
// it: keeping the bridged bar costs lambda * (gaps' area) + its perimeter = 0.5 * 320 + 256 px, removing
// it lambda * (fragments' area) = 0.5 * 640 = 320 px. Seen at sigma 1 the gaps close (period 3 px: the
// blur keeps exp(-(2 pi / 3)^2 / 2) = 11 % of the ripple around the mean 2/3), so the default keeps a bar.
// Thin parts are off here: each fragment is 8 px long and 2 px wide, a thin part by its own rule (length >= 4
// widths, >= 2 R), whose data blur is a quarter of its local radius (0.25 px), which leaves the gaps open.
TEST_CASE("a bar broken by one-pixel gaps is kept by the default and removed by the paper's model", "[data][model]") {
  cv::Mat mask(64, 160, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(20, 28, 120, 8)).setTo(255);
  for (int x = 22; x < 140; x += 3) mask(cv::Rect(x, 28, 1, 8)).setTo(0);
  Options paper;
  paper.model = Model::Paper;
  Options defaults;
  defaults.radius_px = paper.radius_px = 4.0;  // the gaps are no specks to read a radius from
  defaults.keep_thin = false;
  // The continuum TV-L1 answer is empty (a 2 x 8 px fragment pays a perimeter of 20 px for lambda |area| = 8; the
  // whole bar, 416 against 320 for nothing), but a mesh of 1 px cannot tell 1 px gaps from foreground, and on it
  // the minimizer keeps some 150 px (measured: 179 and 202 px at gaps 1e-9 and 1e-7; 0 at 1e-5 was a stop
  // short of it). At 0.5 px the mesh resolves the gaps and the minimizer is empty at every gap tolerance.
  paper.min_size_px = 0.5;
  const Result tv = smooth(mask, paper), ours = smooth(mask, defaults);
  CHECK(ours.report.data_sigma_px == 1.0);
  CHECK(cv::countNonZero(tv.mask) < 50);
  REQUIRE(ours.contours.size() == 1);
  const cv::Rect box = cv::boundingRect(ours.mask);
  CHECK(box.width > 110);
  CHECK(box.height >= 6);
  CHECK(box.height <= 9);
}

TEST_CASE("the tiled blur gives the whole image's blur, bit for bit", "[data][identity]") {
  // The reference: the whole mask as floats, one blur, one threshold.
  const auto whole_image = [](const cv::Mat& binary, double sigma, int border) {
    cv::Mat unit, blurred, out;
    cv::Mat(binary != 0).convertTo(unit, CV_32F, 1.0 / 255.0);
    const int half = static_cast<int>(std::ceil(4.0 * sigma));
    cv::GaussianBlur(unit, blurred, cv::Size(2 * half + 1, 2 * half + 1), sigma, sigma, border);
    cv::compare(blurred, 0.5f, out, cv::CMP_GT);
    return out;
  };
  cv::RNG random(23);
  for (const cv::Size size : {cv::Size(3, 2), cv::Size(64, 64), cv::Size(65, 130), cv::Size(300, 201)}) {
    // Blobs and specks on an empty field, so that some tiles are uniform and some are not, and a full border row.
    cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
    for (int k = 0; k < size.area() / 900 + 2; ++k)
      cv::circle(mask, {random.uniform(0, size.width), random.uniform(0, size.height)}, random.uniform(1, 40),
                 cv::Scalar(255), cv::FILLED);
    for (int k = 0; k < size.area() / 200 + 1; ++k)
      mask.at<unsigned char>(random.uniform(0, size.height), random.uniform(0, size.width)) ^= 255;
    mask.row(0).setTo(255);
    // And a sparse one, two small disks on a large field: most tiles uniform, so the tiles' own blurs are used
    // (the dense one's mixed windows add up to more than the image, so it is blurred whole).
    cv::Mat sparse(size.height * 3, size.width * 3, CV_8UC1, cv::Scalar(0));
    cv::circle(sparse, {sparse.cols / 3, sparse.rows / 2}, 5, cv::Scalar(255), cv::FILLED);
    cv::circle(sparse, {sparse.cols - 2, 1}, 3, cv::Scalar(255), cv::FILLED);  // against a corner
    for (const double sigma : {0.5, 1.3})
      for (const int border : {cv::BORDER_REFLECT, cv::BORDER_CONSTANT}) {
        CHECK(cv::countNonZero(gaussian_threshold(sparse, sigma, border) != whole_image(sparse, sigma, border)) == 0);
        CHECK(cv::countNonZero(gaussian_threshold(~sparse, sigma, border) != whole_image(~sparse, sigma, border)) == 0);
      }
    for (const double sigma : {0.5, 0.75, 1.3, 3.0})
      for (const int border : {cv::BORDER_REFLECT, cv::BORDER_CONSTANT}) {
        INFO(size.width << " x " << size.height << ", sigma " << sigma << ", border " << border);
        CHECK(cv::countNonZero(gaussian_threshold(mask, sigma, border) != whole_image(mask, sigma, border)) == 0);
        CHECK(cv::countNonZero(gaussian_threshold(~mask, sigma, border) != whole_image(~mask, sigma, border)) == 0);
        // On a box only: the whole image's values there, boxes at the sides, the corners and inside, down to 1 px.
        for (int k = 0; k < 12; ++k) {
          const int x = random.uniform(0, size.width), y = random.uniform(0, size.height);
          const cv::Rect box(x, y, random.uniform(1, size.width - x + 1), random.uniform(1, size.height - y + 1));
          INFO("box " << box);
          const cv::Mat reference = whole_image(mask, sigma, border)(box);
          CHECK(cv::countNonZero(gaussian_threshold_in(mask, sigma, border, box) != reference) == 0);
        }
      }
  }
}

TEST_CASE("the tiled blur of a large image on a team gives the whole image's blur, bit for bit", "[data][identity][threads]") {
  // Above a megapixel the tiles are counted and the foreground made and copied by strips on the team.
  cv::Mat sparse(1000, 1100, CV_8UC1, cv::Scalar(0)), dense = sparse.clone();
  cv::circle(sparse, {300, 400}, 40, cv::Scalar(255), cv::FILLED);
  cv::circle(sparse, {1098, 2}, 6, cv::Scalar(255), cv::FILLED);
  cv::RNG random(5);
  for (int k = 0; k < 3000; ++k)
    cv::circle(dense, {random.uniform(0, 1100), random.uniform(0, 1000)}, random.uniform(1, 12), cv::Scalar(255), cv::FILLED);
  const int team = omp_get_max_threads();
  for (const cv::Mat& mask : {sparse, dense})
    for (const int border : {cv::BORDER_REFLECT, cv::BORDER_CONSTANT}) {
      cv::Mat unit, blurred, reference;
      mask.convertTo(unit, CV_32F, 1.0 / 255.0);
      cv::GaussianBlur(unit, blurred, cv::Size(2 * 6 + 1, 2 * 6 + 1), 1.3, 1.3, border);
      cv::compare(blurred, 0.5f, reference, cv::CMP_GT);
      for (const int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        INFO(threads << " threads, border " << border);
        CHECK(cv::countNonZero(gaussian_threshold(mask, 1.3, border) != reference) == 0);
      }
    }
  omp_set_num_threads(team);
}

TEST_CASE("the data blur at the thin parts' scale reads the floor's box only: the same mask as a whole-image floor",
          "[data][identity]") {
  // A disk and a 1 px line (a kept part's floor, 2 / 1 px, on the line and around it) in a 200 x 120 mask; the floor held
  // on its box and the same floor held as a whole image give the same data mask.
  cv::Mat mask(120, 200, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {50, 60}, 30, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(80, 60, 100, 1)).setTo(255);
  PixelMap box_floor;
  box_floor.value = cv::Mat(8, 104, CV_32FC1, cv::Scalar(0.0f));
  box_floor.value(cv::Rect(2, 2, 100, 4)).setTo(2.0f);
  box_floor.origin = cv::Point(78, 56);
  box_floor.image = mask.size();
  box_floor.pixel = 1.0;
  PixelMap whole_floor;
  whole_floor.value = cv::Mat(mask.size(), CV_32FC1, cv::Scalar(0.0f));
  box_floor.value.copyTo(whole_floor.value(box_floor.box()));
  whole_floor.pixel = 1.0;
  const cv::Mat by_box = data_mask(mask, 1.0, box_floor);
  CHECK(cv::countNonZero(by_box != data_mask(mask, 1.0, whole_floor)) == 0);
  // And the floor does its work: the line, blurred away at sigma 1 (its peak 0.38), stays at its own scale (R / 4 =
  // 0.25 px).
  CHECK(cv::countNonZero(data_mask(mask, 1.0)(cv::Rect(120, 60, 20, 1))) == 0);
  CHECK(cv::countNonZero(by_box(cv::Rect(120, 60, 20, 1))) == 20);
}
