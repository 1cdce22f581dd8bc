// Hostile input (issue 18): the pixel budget, non-finite pixels, trivial masks and ring nesting,
// through the library's entry points.
#include <curvesmooth/curvesmooth.hpp>

#include "first_exception.hpp"
#include "synthetic/random_mask.hpp"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace curvesmooth;

TEST_CASE("smooth_contours and smooth refuse an image over the pixel budget with InvalidInput", "[reliability]") {
  const std::vector<Ring> square{{{10, 10}, {20, 10}, {20, 20}, {10, 20}}};
  // 100000^2 used to throw cv::Exception ("Failed to allocate 10000000000 bytes").
  CHECK_THROWS_AS(smooth_contours(square, 100000, 100000), InvalidInput);
  CHECK_THROWS_WITH(smooth_contours(square, 100000, 100000), Catch::Contains("max_pixels"));
  CHECK_THROWS_AS(smooth_contours(square, std::numeric_limits<int>::max(), std::numeric_limits<int>::max()),
                  InvalidInput);  // the product does not overflow

  Options small;
  small.max_pixels = 30 * 30;
  CHECK_THROWS_AS(smooth(cv::Mat(30, 31, CV_8UC1, cv::Scalar(0)), small), InvalidInput);
  CHECK_THROWS_AS(smooth_labels(cv::Mat(31, 30, CV_16UC1, cv::Scalar(0)), small), InvalidInput);
  CHECK_THROWS_AS(smooth_contours(square, 31, 30, small), InvalidInput);
  CHECK(smooth(cv::Mat(30, 30, CV_8UC1, cv::Scalar(0)), small).report.stop == StopReason::Trivial);  // at the budget
  small.max_pixels = 0;
  CHECK_THROWS_AS(validate(small), InvalidInput);
}

TEST_CASE("non-finite pixels are counted and take no part in Otsu's threshold", "[reliability][threshold]") {
  cv::Mat image(64, 64, CV_32FC1, cv::Scalar(0.1));
  image(cv::Rect(16, 16, 32, 32)).setTo(0.9);
  image.at<float>(0, 5) = 0.2f;  // three grey levels: Otsu, not the two-valued rule
  const cv::Mat clean = threshold_image(image);
  CHECK(cv::countNonZero(clean) == 32 * 32);
  CHECK(count_non_finite(image) == 0);
  for (const float special : {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                              std::numeric_limits<float>::quiet_NaN()}) {
    INFO(special);
    cv::Mat hostile = image.clone();
    hostile.at<float>(2, 2) = special;
    CHECK(count_non_finite(hostile) == 1);
    const cv::Mat mask = threshold_image(hostile);  // +inf used to give 0 foreground pixels
    CHECK(cv::countNonZero(mask != clean) == 0);
    ThresholdOptions inverted;
    inverted.invert = true;
    CHECK(threshold_image(hostile, inverted).at<unsigned char>(2, 2) == 255);  // background, then inverted
  }
  cv::Mat colour(4, 4, CV_32FC3, cv::Scalar(0, 0, 0));
  colour.at<cv::Vec3f>(1, 1)[2] = std::numeric_limits<float>::quiet_NaN();
  CHECK(count_non_finite(colour) == 1);
  CHECK(count_non_finite(cv::Mat(4, 4, CV_16UC1, cv::Scalar(7))) == 0);
}

TEST_CASE("image headers give the size without decoding, and cut or foreign bytes give none", "[reliability][io]") {
  cv::Mat image(23, 37, CV_8UC1, cv::Scalar(0));
  cv::circle(image, {18, 11}, 8, cv::Scalar(255), cv::FILLED);
  for (const char* extension : {".png", ".jpg", ".tif", ".bmp", ".pgm", ".webp"}) {
    INFO(extension);
    std::vector<unsigned char> bytes;
    REQUIRE(cv::imencode(extension, image, bytes));
    const std::optional<HeaderSize> size = image_size_from_header(bytes.data(), bytes.size());
    REQUIRE(size);
    CHECK(size->width == 37);
    CHECK(size->height == 23);
    // Every cut of the header is either the right size or none, never a crash or a wrong size.
    for (std::size_t cut = 0; cut < std::min<std::size_t>(bytes.size(), 64); ++cut) {
      const std::optional<HeaderSize> part = image_size_from_header(bytes.data(), cut);
      if (part) CHECK((part->width == 37 && part->height == 23));
    }
  }
  const std::string text = "this is not an image";
  CHECK(!image_size_from_header(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
  CHECK(!image_size_from_header(nullptr, 0));
}

TEST_CASE("an all-background or all-foreground mask is answered without a mesh", "[reliability]") {
  for (const int value : {0, 255}) {
    INFO(value);
    const cv::Mat mask(2000, 3000, CV_8UC1, cv::Scalar(value));
    const Result result = smooth(mask);
    CHECK(result.report.stop == StopReason::Trivial);
    CHECK(result.report.cycles.empty());
    CHECK(result.report.vertices == 0);
    CHECK(cv::countNonZero(result.mask != mask) == 0);
    CHECK(result.contours.size() == (value ? 1u : 0u));
  }
}

TEST_CASE("a curve far outside the image is answered at once and converged on either mesh", "[reliability][solver]") {
  // The fuzz finding smooth_contours_no_convergence_14x17: corners at 1e88 to 1e228 px. psi0 was 1e87 at every
  // vertex, so P(phi) was 1e-16 of rounding and the relative gap stayed at 0.26 for 2 million steps (86 s
  // sanitized). Now psi0 is capped at the domain's diameter and the gap rule reads only what rounding resolves.
  const std::vector<Ring> far{{{1.7166868798909351e+88, -1.1831921229491204e+83},
                               {-7.6444996233199763e-200, 6.5602884420734828e+195},
                               {1.1757949593504143e+214, 5.7095143501568076e+228},
                               {3.9435593806258863e+180, 3.68523182856127e+123}}};
  for (const MeshMode mesh : {MeshMode::Uniform, MeshMode::Adaptive}) {
    Options options;
    options.radius_px = 6.4;
    options.mesh = mesh;
    const Result result = smooth_contours(far, 14, 17, options);
    CHECK(cv::countNonZero(result.mask) == 0);
    CHECK(result.contours.empty());
    for (const CycleStats& cycle : result.report.cycles) {
      CHECK(cycle.steady);
      CHECK(cycle.steps <= 100);  // a constant problem: steady at its first checks
    }
  }
  // A square meeting the image and the same square moved 1e12 px away give the answers they must: kept, empty.
  const std::vector<Ring> square{{{4, 4}, {12, 4}, {12, 12}, {4, 12}}};
  const std::vector<Ring> moved{{{4e12, 4}, {12e12, 4}, {12e12, 12}, {4e12, 12}}};
  CHECK(cv::countNonZero(smooth_contours(square, 16, 16).mask) > 40);
  const Result away = smooth_contours(moved, 16, 16);
  CHECK(cv::countNonZero(away.mask) == 0);
  for (const CycleStats& cycle : away.report.cycles) CHECK(cycle.steady);
}

TEST_CASE("a radius below a pixel does not refine the mesh below a quarter pixel", "[reliability][mesh]") {
  // The mesh resolves a quarter of the radius, but R 0.5 px asked for 1/8 px: 73223 vertices and 30 s sanitized on a
  // 32 x 32 noise mask (a fuzz input). An equilateral mesh of size s holds 2 / (sqrt(3) s^2) vertices per px^2;
  // at s = 1/4 px over the whole image that is 18919 here, and half again allows the boundary and the gradation.
  const cv::Mat noise = synthetic::random_mask(32, 32, 7);
  Options options;
  options.radius_px = 0.5;
  const Result result = smooth(noise, options);
  const double quarter_pixel_mesh = 2.0 / (std::sqrt(3.0) * 0.25 * 0.25) * 32 * 32;
  CHECK(result.report.vertices <= 1.5 * quarter_pixel_mesh);
  for (const CycleStats& cycle : result.report.cycles) CHECK(cycle.steady);
}

TEST_CASE("an exception in a parallel loop's iteration reaches the loop's caller, the first one kept", "[reliability]") {
  FirstException failure;
  std::vector<int> done(1000, 0);
#pragma omp parallel for num_threads(3)
  for (int k = 0; k < 1000; ++k)
    failure.run([&] {
      if (k % 250 == 17) throw std::runtime_error("iteration " + std::to_string(k));
      done[k] = 1;
    });
  CHECK_THROWS_WITH(failure.rethrow(), Catch::Matchers::StartsWith("iteration "));
  CHECK(std::count(done.begin(), done.end(), 1) == 996);  // the other iterations ran
  FirstException none;
  CHECK_NOTHROW(none.rethrow());
}
