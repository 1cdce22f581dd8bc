// threshold_image: two-valued images as masks, Otsu, fixed, adaptive, blurred and alpha thresholds, bad input.
#include <curvesmooth/curvesmooth.hpp>

#include "support/test_support.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

using namespace curvesmooth;
using namespace curvesmooth::test;

TEST_CASE("a two-valued image is a mask as it is, whatever its values and type", "[front][threshold]") {
  cv::Mat shape(20, 30, CV_8UC1, cv::Scalar(0));
  cv::circle(shape, {15, 10}, 6, cv::Scalar(255), cv::FILLED);
  struct Case {
    const char* name;
    cv::Mat image;
  };
  cv::Mat bits = shape / 255, sixteen, colour, low_high;
  shape.convertTo(sixteen, CV_16U, 30000.0 / 255.0, 100.0);  // 100 and 30100
  cv::Mat red(shape.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  red.setTo(cv::Scalar(0, 0, 255), shape);  // a red disk on white: red is darker, so it is background
  shape.convertTo(low_high, CV_32F, 1.0 / 255.0, -0.5);
  const Case cases[] = {{"0/1 8-bit", bits}, {"16-bit 100/30100", sixteen}, {"float -0.5/0.5", low_high}};
  for (const Case& c : cases) {
    INFO(c.name);
    CHECK(mismatches(threshold_image(c.image), shape) == 0);
  }
  // Otsu or a fixed value would say the same for these; the rule matters when they disagree:
  ThresholdOptions fixed;
  fixed.method = ThresholdMethod::Fixed;
  fixed.value = 1000.0;  // above both values of the 0/1 image, still a mask as it is
  CHECK(mismatches(threshold_image(bits, fixed), shape) == 0);
  cv::Mat white_disk = cv::Mat(shape.size(), CV_8UC1, cv::Scalar(255)) - shape;
  CHECK(mismatches(threshold_image(red), white_disk) == 0);
  ThresholdOptions inverted;
  inverted.invert = true;
  CHECK(mismatches(threshold_image(red, inverted), shape) == 0);
  // The integer masks' own path: inverted, and on a view into a larger image (rows not contiguous).
  CHECK(mismatches(threshold_image(bits, inverted), ~shape) == 0);
  CHECK(mismatches(threshold_image(sixteen, inverted), ~shape) == 0);
  cv::Mat larger(40, 50, CV_16UC1, cv::Scalar(100));
  sixteen.copyTo(larger(cv::Rect(7, 9, shape.cols, shape.rows)));
  CHECK(mismatches(threshold_image(larger(cv::Rect(7, 9, shape.cols, shape.rows))), shape) == 0);
}

TEST_CASE("constant images are all background when zero and all foreground otherwise", "[front][threshold]") {
  CHECK(cv::countNonZero(threshold_image(cv::Mat(4, 5, CV_8UC1, cv::Scalar(0)))) == 0);
  CHECK(cv::countNonZero(threshold_image(cv::Mat(4, 5, CV_16UC1, cv::Scalar(7)))) == 20);
  CHECK(cv::countNonZero(threshold_image(cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)))) == 1);
  ThresholdOptions inverted;
  inverted.invert = true;
  CHECK(cv::countNonZero(threshold_image(cv::Mat(4, 5, CV_8UC1, cv::Scalar(255)), inverted)) == 0);
}

TEST_CASE("Otsu agrees with OpenCV on 8 bit and gives the same mask on the same image in 16 bit",
          "[front][threshold]") {
  cv::Mat image(64, 80, CV_8UC1);
  cv::randn(image, 70, 20);
  cv::Mat bright(image.size(), CV_8UC1);
  cv::randn(bright, 170, 25);
  cv::Mat disk = disk_mask(image.size(), {40, 32}, 18);
  bright.copyTo(image, disk);
  cv::Mat expected;
  cv::threshold(image, expected, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const cv::Mat mask = threshold_image(image);
  CHECK(mismatches(mask, expected) == 0);
  cv::Mat sixteen;
  image.convertTo(sixteen, CV_16U, 257.0);  // 0..255 -> 0..65535 exactly
  CHECK(mismatches(threshold_image(sixteen), expected) == 0);
  CHECK(mismatches(mask, disk) < 0.02 * disk.total());  // the classes overlap by about 2 sigma
}

TEST_CASE("fixed, adaptive, blurred and alpha thresholds find the shape", "[front][threshold]") {
  const cv::Mat disk = disk_mask({96, 96}, {48, 48}, 20);
  // Fixed: foreground strictly above the value.
  cv::Mat ramp(1, 4, CV_8UC1);
  ramp.at<unsigned char>(0, 0) = 10, ramp.at<unsigned char>(0, 1) = 50, ramp.at<unsigned char>(0, 2) = 51,
                            ramp.at<unsigned char>(0, 3) = 200;
  ThresholdOptions fixed;
  fixed.method = ThresholdMethod::Fixed;
  fixed.value = 50;
  const cv::Mat ramp_mask = threshold_image(ramp, fixed);
  CHECK(ramp_mask.at<unsigned char>(0, 1) == 0);
  CHECK(ramp_mask.at<unsigned char>(0, 2) == 255);

  // Adaptive: a disk 40 levels above a strong left-to-right illumination gradient, which defeats
  // any global threshold.
  // The neighbourhood must be large against the shape (here sigma about 9 px against radius 10).
  const cv::Mat small_disk = disk_mask({96, 96}, {40, 48}, 10);
  cv::Mat lit(disk.size(), CV_8UC1);
  for (int y = 0; y < lit.rows; ++y)
    for (int x = 0; x < lit.cols; ++x) lit.at<unsigned char>(y, x) = static_cast<unsigned char>(20 + 2 * x);
  cv::add(lit, cv::Scalar(40), lit, small_disk);
  ThresholdOptions adaptive;
  adaptive.method = ThresholdMethod::Adaptive;
  adaptive.adaptive_block_px = 61;
  // Near the left and right sides the replicated border biases the local mean of a ramp; compare inside.
  const cv::Rect inner(12, 0, 72, 96);
  CHECK(mismatches(threshold_image(lit, adaptive)(inner), small_disk(inner)) < 0.01 * disk.total());
  cv::Mat global;
  cv::threshold(lit, global, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  CHECK(mismatches(global, small_disk) > 0.2 * disk.total());  // a global threshold cannot do it

  // Blur: salt noise on the background is gone after a pre-blur, not before.
  cv::Mat noisy(disk.size(), CV_8UC1, cv::Scalar(40));
  noisy.setTo(cv::Scalar(200), disk);
  std::mt19937 random(3);
  for (int k = 0; k < 150; ++k) noisy.at<unsigned char>(random() % 96, random() % 96) = 255;
  ThresholdOptions blurred;
  blurred.blur_sigma_px = 1.5;
  CHECK(mismatches(threshold_image(noisy, blurred), disk) < mismatches(threshold_image(noisy), disk));

  // Alpha: a shape given only by its opacity (colour constant black).
  cv::Mat bgra(disk.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  bgra.setTo(cv::Scalar(0, 0, 0, 255), disk);
  CHECK(mismatches(threshold_image(bgra), disk) == 0);
}

TEST_CASE("bad images and threshold options throw InvalidInput", "[front][threshold][errors]") {
  CHECK_THROWS_AS(threshold_image(cv::Mat()), InvalidInput);
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC(5), cv::Scalar::all(0))), InvalidInput);
  ThresholdOptions bad_block;
  bad_block.adaptive_block_px = 4;
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad_block), InvalidInput);
  ThresholdOptions bad_blur;
  bad_blur.blur_sigma_px = -1;
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad_blur), InvalidInput);
  ThresholdOptions bad_value;
  bad_value.method = ThresholdMethod::Fixed;
  bad_value.value = std::nan("");
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad_value), InvalidInput);
}
