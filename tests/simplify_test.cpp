// simplify: vertices within the tolerance, valid nested rings; validity_problem.
#include <curvesmooth/curvesmooth.hpp>

#include "support/test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace curvesmooth;
using namespace curvesmooth::test;

namespace {

// A noisy closed ring (radial noise around a circle), counter-clockwise (positive area) unless reversed.
Ring noisy_circle(Point2 centre, double r, double amplitude, int points, unsigned seed, bool reverse = false) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Ring ring;
  for (int k = 0; k < points; ++k) {
    const double t = 2.0 * M_PI * k / points, radius = r + noise(random);
    ring.push_back({centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)});
  }
  if (reverse) std::reverse(ring.begin(), ring.end());
  return ring;
}

double distance_to_ring(const Point2& p, const Ring& ring) {
  double best = INFINITY;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point2& a = ring[k];
    const Point2& b = ring[(k + 1) % ring.size()];
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

}  // namespace

TEST_CASE("simplify removes vertices within the tolerance and keeps close nested rings valid", "[geometry][simplify]") {
  // Alternating outer rings and holes, 1.2 px apart, each with 0.5 px noise: a tolerance of 2 px would
  // let plain Douglas-Peucker cut straight through the neighbours.
  std::vector<Contour> contours;
  for (int k = 0; k < 6; ++k) {
    const bool hole = k % 2 == 1;
    contours.push_back({noisy_circle({50, 50}, 40.0 - 1.7 * k, 0.25, 400, 10 + k, hole), hole, k - 1});
  }
  for (int k = 0; k < 40; ++k)  // small islands in the innermost hole, near each other
    contours.push_back({noisy_circle({35 + 4.0 * (k % 8), 40 + 4.0 * (k / 8)}, 1.2, 0.2, 24, 100 + k), false, 5});
  REQUIRE(validity_problem(contours).empty());
  for (double tolerance : {0.3, 1.0, 2.0, 8.0}) {
    INFO("tolerance " << tolerance);
    const std::vector<Contour> simple = simplify(contours, tolerance);
    REQUIRE(simple.size() == contours.size());
    CHECK(validity_problem(simple).empty());
    std::size_t before = 0, after = 0;
    double worst = 0.0;
    for (std::size_t r = 0; r < contours.size(); ++r) {
      before += contours[r].points.size();
      after += simple[r].points.size();
      CHECK(simple[r].points.size() >= 3);
      CHECK(simple[r].hole == contours[r].hole);
      CHECK(simple[r].parent == contours[r].parent);
      for (const Point2& p : contours[r].points) worst = std::max(worst, distance_to_ring(p, simple[r].points));
    }
    CHECK(after < before);
    CHECK(worst <= tolerance * (1 + 1e-9));  // Douglas-Peucker's bound on every removed point
  }
  CHECK(simplify(contours, 0.0).size() == contours.size());
  CHECK_THROWS_AS(simplify(contours, -1.0), InvalidInput);
}

TEST_CASE("validity_problem finds crossings, bad orientation and bad nesting", "[geometry][simplify]") {
  const Contour square{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, false, -1};
  CHECK(validity_problem({square}).empty());
  const Contour bow_tie{{{10, 0}, {14, 4}, {14, 0}, {10, 4}}, false, -1};
  CHECK(!validity_problem({bow_tie}).empty());
  const Contour crossing{{{2, 2}, {6, 2}, {6, 6}, {2, 6}}, false, -1};
  CHECK(!validity_problem({square, crossing}).empty());
  Contour reversed = square;
  std::reverse(reversed.points.begin(), reversed.points.end());
  CHECK(!validity_problem({reversed}).empty());  // outer ring with negative area
  const Contour lost_hole{{{20, 20}, {20, 21}, {21, 21}}, true, 0};
  CHECK(!validity_problem({square, lost_hole}).empty());  // its parent does not contain it
}
