// Corner keeping (issue 6): corner detection, the corner lambda field, and the bars on noisy
// shapes of known geometry at 512 px (tools/bench/support/synthetic/corner_shapes.hpp; noise: outline samples every
// 2 px moved radially by uniform noise in [-1.5, 1.5] px).
#include "corners/corners.hpp"
#include "synthetic/corner_shapes.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace curvesmooth;

namespace {

constexpr double kNoisePx = 1.5;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// A square of side `side` (normalized) with its corners rounded by arcs of radius r, sampled densely.
Polyline rounded_square(Vec2 centre, double side, double r) {
  Polyline ring;
  const double half = 0.5 * side - r;
  const Vec2 arc_centre[4] = {{centre.x + half, centre.y + half}, {centre.x - half, centre.y + half},
                              {centre.x - half, centre.y - half}, {centre.x + half, centre.y - half}};
  for (int q = 0; q < 4; ++q)
    for (int k = 0; k <= 200; ++k) {
      const double angle = M_PI / 2 * (q + k / 200.0);
      ring.push_back(arc_centre[q] + r * Vec2{std::cos(angle), std::sin(angle)});
    }
  return ring;
}

}  // namespace

TEST_CASE("corner detection finds the tips of a rounded square where its sides meet, and none on a circle",
          "[corners][detect]") {
  const double pixel = 1.0 / 512, lambda = 2.0 / (30 * pixel);  // radius 30 px: arcs of 1/lambda = 15 px
  const std::vector<Corner> corners = detect_corners({rounded_square({0.5, 0.5}, 0.5, 1.0 / lambda)}, pixel, lambda);
  REQUIRE(corners.size() == 4);
  for (const Corner& c : corners) {
    // The tips are the square's corners, although the curve passes 0.41 / lambda = 6.2 px inside them
    // (the line fit of the straight sides is exact up to the 0.5 px resampling).
    const double dx = std::abs(c.tip.x - 0.5) - 0.25, dy = std::abs(c.tip.y - 0.5) - 0.25;
    CHECK(std::hypot(dx, dy) < 0.25 * pixel);
    CHECK(std::abs(c.turn) == Approx(M_PI / 2).margin(0.01));  // the angle between the fitted sides
  }
  const Polyline circle = synthetic::circle({0.5, 0.5}, 160 * pixel, 2000);
  CHECK(detect_corners({circle}, pixel, lambda).empty());
  CHECK(detect_corners({circle}, pixel, 2.0 / (4 * pixel)).empty());
}

// A speck merged into a round shape leaves a bump: the chords around it turn sharply, but the sides on
// either side are arcs of one circle that meet nearly in line, so it is no corner.
TEST_CASE("corner detection ignores a bump on a circle", "[corners][detect]") {
  const double pixel = 1.0 / 512, lambda = 2.0 / (4 * pixel);
  for (const double height_px : {2.0, 4.0, 6.0}) {
    Polyline ring;
    const double r = 150 * pixel;
    for (int k = 0; k < 4000; ++k) {
      const double angle = 2 * M_PI * k / 4000, arc_px = (angle - M_PI / 3) * r / pixel;
      const double bump = height_px * pixel * std::exp(-arc_px * arc_px / (2 * 3.0 * 3.0));
      ring.push_back(Vec2{0.5, 0.5} + (r + bump) * Vec2{std::cos(angle), std::sin(angle)});
    }
    INFO("bump of " << height_px << " px");
    CHECK(detect_corners({ring}, pixel, lambda).empty());
  }
}

TEST_CASE("the corner lambda is the base lambda far from tips and c / d near them", "[corners][lambda]") {
  const double pixel = 1.0 / 512, lambda = 64.0;
  const CornerSettings settings;
  const std::vector<Corner> corners{{{0.5, 0.5}, M_PI / 2, {0.5, 0.5}}};
  const std::vector<Vec2> points{{0.5, 0.5}, {0.5 + 0.01, 0.5}, {0.9, 0.9}};
  const std::vector<double> field = corner_lambda(points, corners, lambda, pixel, settings);
  CHECK(field[0] == Approx(settings.strength / (settings.tip_floor_px * pixel)));  // capped at the floor distance
  CHECK(field[1] == Approx(settings.strength / 0.01));
  CHECK(field[2] == Approx(lambda));
  CHECK(corner_lambda(points, {}, lambda, pixel) == std::vector<double>(3, lambda));  // no corners: constant
}

TEST_CASE("with corners, each corner of a noisy polygon is kept within 2 px, and without them it is rounded",
          "[corners][smooth][slow]") {
  const synthetic::CornerShape shape = GENERATE(synthetic::noisy_square(512, kNoisePx),
                                                synthetic::noisy_triangle(512, kNoisePx),
                                                synthetic::noisy_l_shape(512, kNoisePx));
  // Opening of each corner of the clean polygon, for the rounding predicted by SPEC.md section 2.
  std::vector<double> opening;
  const std::size_t n = shape.polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 a = shape.polygon[(k + n - 1) % n], c = shape.polygon[k], b = shape.polygon[(k + 1) % n];
    const double u = std::atan2(a.y - c.y, a.x - c.x), v = std::atan2(b.y - c.y, b.x - c.x);
    double angle = std::abs(u - v);
    if (angle > M_PI) angle = 2 * M_PI - angle;
    opening.push_back(angle);  // the inner corner of the L is 90 degrees of background: same rounding
  }
  for (const double radius : {4.0, 30.0}) {
    INFO(shape.name << ", radius " << radius << " px");
    Options options;
    options.radius_px = radius;
    const Result plain = smooth(shape.mask, options);
    options.corners = true;
    const Result kept = smooth(shape.mask, options);
    const synthetic::ShapeDeviation off = synthetic::measure(shape, plain.contours, 5.0);
    const synthetic::ShapeDeviation on = synthetic::measure(shape, kept.contours, 5.0);
    INFO("corner distances off: " << Catch::Detail::stringify(off.corner) << ", on: " << Catch::Detail::stringify(on.corner));
    INFO("sides (> 5 px from corners) off: " << off.side_max << " px, on: " << on.side_max << " px");
    REQUIRE(kept.contours.size() == 1);
    for (double d : on.corner) CHECK(d <= 2.0);  // the bar
    // Corners on are closer to the true corners than corners off (the "show the difference").
    CHECK(sum(on.corner) < sum(off.corner));
    if (radius == 30.0) {
      // Without corners, a corner of opening theta is rounded by an arc of radius 1/lambda = R/2 px
      // (SPEC.md section 2), whose distance to the tip is (1/lambda)(1/sin(theta/2) - 1): 6.2 px at
      // 90 degrees, 15 px at 60. Allow 30 % for noise and the discrete solve.
      for (std::size_t k = 0; k < n; ++k) {
        const double predicted = radius / 2 * (1.0 / std::sin(opening[k] / 2) - 1.0);
        CHECK(off.corner[k] > 0.7 * predicted);
        CHECK(off.corner[k] > on.corner[k] + 3.0);
      }
    }
    // Straight sides: the bar is < 1 px. TV-L1 alone keeps one-pixel steps of the rasterized
    // noise (1.0 to 1.65 px, BENCHMARKS.md "Corner keeping"); the default model's polish (issue 8)
    // evens them out while its corner guard leaves the tips alone.
    CHECK(on.side_max < 1.0);
    if (radius == 4.0) CHECK(on.side_max <= off.side_max + 0.1);
  }
}

TEST_CASE("a noisy circle comes out no worse with corners than without", "[corners][smooth]") {
  const synthetic::CornerShape shape = synthetic::noisy_circle(512, kNoisePx);
  for (const double radius : {4.0, 30.0}) {
    INFO("radius " << radius << " px");
    Options options;
    options.radius_px = radius;
    const double plain = synthetic::measure(shape, smooth(shape.mask, options).contours, 0.0).mean;
    options.corners = true;
    const double kept = synthetic::measure(shape, smooth(shape.mask, options).contours, 0.0).mean;
    INFO("mean distance to the clean circle: off " << plain << " px, on " << kept << " px");
    CHECK(kept <= 1.10 * plain);  // the bar: within 10 %
  }
}

TEST_CASE("the uniform mesh keeps corners too", "[corners][uniform][slow]") {
  const synthetic::CornerShape shape = synthetic::noisy_square(256, kNoisePx);
  Options options;
  options.mesh = MeshMode::Uniform;
  options.radius_px = 15.0;  // arcs of 7.5 px: 3.1 px from the tips without corners
  options.corners = true;
  const Result result = smooth(shape.mask, options);
  const synthetic::ShapeDeviation d = synthetic::measure(shape, result.contours, 5.0);
  INFO("corner distances: " << Catch::Detail::stringify(d.corner));
  CHECK(result.report.cycles.size() == 2);  // the base solve, then the solve with the corner field
  for (double c : d.corner) CHECK(c <= 2.0);
}
