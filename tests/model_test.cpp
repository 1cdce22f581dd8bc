// The two models (issue 8): Model::Paper is the paper's TV-L1 alone, Model::Polished (the default)
// adds the curve-flow polish. Identities between the options, and what the polish does on noise whose
// spectrum is known.
#include "geometry/rings.hpp"
#include "synthetic/corner_shapes.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>

using namespace curvesmooth;

TEST_CASE("Model::Paper ignores the polish and the data blur, and with both at 0 the polished model is the paper's", "[model]") {
  const synthetic::CornerShape shape = synthetic::noisy_circle(256, 1.5);
  Options paper;
  paper.model = Model::Paper;
  paper.polish_px = 4.0;  // both ignored by the paper's model
  paper.data_sigma_px = 1.0;
  Options zero;  // the polished model with both of its stages off
  zero.polish_px = 0.0;
  zero.data_sigma_px = 0.0;
  Options defaults;
  defaults.radius_px = paper.radius_px = zero.radius_px = 4.0;  // the polish and data sigma are capped by R
  const Result a = smooth(shape.mask, paper), b = smooth(shape.mask, zero), polished = smooth(shape.mask, defaults);
  CHECK(a.report.polish_px == 0.0);
  CHECK(a.report.polish_guard_points == 0);
  CHECK(a.report.data_sigma_px == 0.0);
  CHECK(b.report.polish_px == 0.0);
  CHECK(b.report.data_sigma_px == 0.0);
  CHECK(polished.report.data_sigma_px == Options{}.data_sigma_px);
  CHECK(polished.report.polish_px == Options{}.polish_px);  // the default polishes, at min(polish, radius)
  // Same model, same answer, bit for bit (the mesh is repeatable: tests/determinism_test.cpp).
  REQUIRE(a.contours.size() == b.contours.size());
  CHECK(cv::countNonZero(a.mask != b.mask) == 0);
  CHECK(a.report.energy == b.report.energy);
}

// The noisy circle's outline is sampled every 2 px and each sample moved by uniform noise in
// [-1.5, 1.5] px: the noise's energy lies at wavelengths of 4 to 8 px and below. TV-L1 at radius 4 px
// keeps what curves less than lambda = 1/2 px^-1, that is most of it; the polish (sigma 4 px, t = 8 px^2,
// 4 implicit steps) damps a wavelength of 8 px by (1 + t k^2 / 4)^-4 = 0.04 and shorter ones more. What is
// left is the noise's long-wavelength part, which no smoother at this scale can tell from the shape, and
// the t / r = 0.05 px shrinkage of the circle.
TEST_CASE("the polish removes the wiggle TV-L1 keeps on a noisy circle", "[model]") {
  const synthetic::CornerShape shape = synthetic::noisy_circle(512, 1.5);
  Options paper;
  paper.model = Model::Paper;
  const synthetic::ShapeDeviation tv = synthetic::measure(shape, smooth(shape.mask, paper).contours, 0.0);
  const synthetic::ShapeDeviation polished = synthetic::measure(shape, smooth(shape.mask).contours, 0.0);
  INFO("mean distance to the clean circle: paper " << tv.mean << " px, polished " << polished.mean << " px");
  INFO("largest: paper " << tv.max << " px, polished " << polished.max << " px");
  // The input's own error is about half the noise amplitude, 0.75 px mean; TV-L1 keeps most of it.
  CHECK(tv.mean > 0.4);
  // The polish removes most of what TV-L1 kept: at least a third of the mean error goes, and the
  // largest deviation goes down too (seeds 1 to 8: 0.82 to 1.16 px, against TV-L1's 1.6 here).
  CHECK(polished.mean < 0.67 * tv.mean);
  CHECK(polished.max < 0.8 * tv.max);
}

TEST_CASE("at a small radius the polish leaves a band the solve kept in one piece", "[model][thin]") {
  // A disk with a straight and a slanted band 3 px wide. TV-L1 at R 2 to 3 px keeps them. The heat-flow polish of
  // session 8, at 1.5 R (3.75 to 4 px), cut the slanted band into 4 pieces, and its sigma was capped at
  // (R - 1 px) / 0.6. The curve flow keeps every curve embedded and gives each ring its area back, so the band's
  // sides do not meet at min(4 px, 1.5 R).
  cv::Mat mask(80, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {30, 40}, 20, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(45, 39, 105, 3)).setTo(255);
  for (int t = 0; t < 90; ++t) {
    const int x = 45 + t, y = 40 + static_cast<int>(std::lround(t * 0.35));
    mask(cv::Rect(x, y - 1, 1, 3)).setTo(255);
  }
  for (const double radius : {2.0, 2.5, 3.0}) {
    INFO("radius " << radius << " px");
    Options options;
    options.radius_px = radius;
    const Result result = smooth(mask, options);
    CHECK(result.contours.size() == 1);
    cv::Mat labels;
    CHECK(cv::connectedComponents(result.mask, labels, 8) == 2);  // the background and one piece
    CHECK(result.report.polish_px == Approx(std::min(Options{}.polish_px, 1.5 * radius)));
  }
}

TEST_CASE("a one-pixel line that is a thin part survives the data blur", "[model][thin]") {
  // The data blur (sigma 1 px) erases a 1 px line: G_1 * line peaks at erf(0.5 / sqrt 2) = 0.38 < 1/2. Found on the
  // blurred mask, the line was gone before it could be a thin part (0 kept, 0 of its 80 px). The blur now follows
  // the thin part's local radius R(x) / 4 = 0.125 px, so the line is data, found, and kept at its width.
  cv::Mat mask(80, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {30, 40}, 20, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(45, 40, 95, 1)).setTo(255);
  Options options;
  options.radius_px = 5.0;
  const Result result = smooth(mask, options);
  CHECK(result.report.thin_parts == 1);
  CHECK(result.report.data_sigma_px == 1.0);
  CHECK(cv::countNonZero(result.mask(cv::Rect(60, 38, 80, 5))) >= 70);  // the line, nearly to its end
  cv::Mat labels;
  CHECK(cv::connectedComponents(result.mask, labels, 8) == 2);
}

// The paper's model keeps a disk above the critical radius as it is (Chan and Esedoglu); curve-shortening
// flow alone would take t / r = (4^2 / 2) / 30 = 0.27 px off its radius. The polish's flow keeps each ring's
// area, so the default's contour has the paper model's area to within a few hundredths of a pixel (the data
// blur's own sigma^2 / 2r = 0.017 px, and the mesh).
TEST_CASE("the default keeps a clean disk's radius", "[polish][model]") {
  cv::Mat mask(128, 128, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {64, 64}, 30, cv::Scalar(255), cv::FILLED);
  Options paper;
  paper.model = Model::Paper;
  const Result tv = smooth(mask, paper), ours = smooth(mask);
  REQUIRE(tv.contours.size() == 1);
  REQUIRE(ours.contours.size() == 1);
  auto radius = [](const Contour& c) {
    Polyline ring;
    for (const Point2& p : c.points) ring.push_back({p.x, p.y});
    return std::sqrt(std::abs(0.5 * twice_signed_area(ring)) / 3.14159265358979323846);
  };
  INFO("paper " << radius(tv.contours[0]) << " px, default " << radius(ours.contours[0]) << " px");
  CHECK(std::abs(radius(ours.contours[0]) - radius(tv.contours[0])) < 0.05);
}

TEST_CASE("report.seconds is the whole call: at least its parts, at most the caller's own clock", "[model]") {
  // It used to start after the pixel stages (threshold, radius estimate, thin parts, data blur, boundary), 0.6 s
  // of a 2.7 s call at 4096 px that the CLI's summary and --stats left out.
  const synthetic::CornerShape shape = synthetic::noisy_circle(256, 1.5);
  const auto before = std::chrono::steady_clock::now();
  const Result result = smooth(shape.mask, Options{});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  double parts = result.report.polish_seconds;
  for (const CycleStats& cycle : result.report.cycles) parts += cycle.solve_seconds + cycle.remesh_seconds;
  REQUIRE(!result.report.cycles.empty());
  CHECK(result.report.seconds >= parts);
  CHECK(result.report.seconds <= wall);
  // An empty mask is answered before any mesh, and its time is still counted (it was 0).
  CHECK(smooth(cv::Mat(256, 256, CV_8UC1, cv::Scalar(0)), Options{}).report.seconds > 0.0);
}
