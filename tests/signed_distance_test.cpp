#include "level_set/signed_distance.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace curvesmooth;

TEST_CASE("a polygonized circle's distance is within the chord error of the analytic one", "[distance][analytic]") {
  const Vec2 centre{0.5, 0.5};
  const double r = 0.3;
  const int n = 200;
  const SignedDistance psi({synthetic::circle(centre, r, n)});
  const double chord_error = r * (1.0 - std::cos(M_PI / n));  // sagitta of one chord
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{coordinate(random), coordinate(random)};
    const double exact = distance(p, centre) - r;
    CHECK(std::abs(psi(p) - exact) <= chord_error + 1e-12);
  }
}

TEST_CASE("points inside a hole are positive and inside the ring between are negative", "[distance][sign]") {
  const Vec2 centre{0.5, 0.5};
  const SignedDistance psi({synthetic::circle(centre, 0.4, 64), synthetic::circle(centre, 0.2, 64)});
  CHECK(psi(centre) > 0.0);                      // in the hole
  CHECK(psi({0.5 + 0.3, 0.5}) < 0.0);            // in the annulus
  CHECK(psi({0.02, 0.02}) > 0.0);                // outside
  CHECK(psi(centre) == Approx(0.2 * std::cos(M_PI / 64)).epsilon(1e-9));  // distance to the inner polygon's edge
}

TEST_CASE("several components each get their own sign and distance", "[distance][sign]") {
  const SignedDistance psi({synthetic::circle({0.25, 0.5}, 0.1, 100), synthetic::circle({0.75, 0.5}, 0.1, 100)});
  CHECK(psi({0.25, 0.5}) < 0.0);
  CHECK(psi({0.75, 0.5}) < 0.0);
  CHECK(psi({0.5, 0.5}) == Approx(0.15).epsilon(1e-3));
}

TEST_CASE("a one-pixel-wide feature is resolved", "[distance][sign]") {
  // A strip 1/512 wide: its centre line is inside, at half a pixel from both sides.
  const double pixel = 1.0 / 512.0;
  const Polyline strip{{0.2, 0.5}, {0.8, 0.5}, {0.8, 0.5 + pixel}, {0.2, 0.5 + pixel}};
  const SignedDistance psi({strip});
  CHECK(psi({0.5, 0.5 + 0.5 * pixel}) == Approx(-0.5 * pixel).epsilon(1e-9));
  CHECK(psi({0.5, 0.5 + 1.5 * pixel}) == Approx(0.5 * pixel).epsilon(1e-9));
  CHECK(psi({0.5, 0.5 - 0.5 * pixel}) == Approx(0.5 * pixel).epsilon(1e-9));
}

TEST_CASE("evaluating many points gives each the value of its own query, the sides passed on included",
          "[distance][sign]") {
  // evaluate() gives a point the side of the point before it when it lies in that point's disk free of the curve;
  // the values must be those of one query at a time: a noisy ring with a hole, points on a fine lattice (most
  // inherit a side) and points on and next to the curve's vertices and edges (few may).
  const Vec2 centre{0.5, 0.5};
  const Polyline outer = synthetic::radial_noise(synthetic::circle(centre, 0.35, 300), centre, 0.02, 5);
  const Polyline hole = synthetic::circle(centre, 0.12, 80);
  const SignedDistance psi({outer, {hole.rbegin(), hole.rend()}});
  std::vector<Vec2> points;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 200; ++j) points.push_back({i / 200.0, j / 200.0});
  for (const Polyline* ring : {&outer, &hole})
    for (std::size_t k = 0; k < ring->size(); ++k) {
      const Vec2 a = (*ring)[k], b = (*ring)[(k + 1) % ring->size()];
      for (const double t : {0.0, 0.5})
        for (const double offset : {0.0, 1e-12, -1e-12, 1e-7, -1e-7}) points.push_back(a + t * (b - a) + Vec2{offset, offset});
    }
  const std::vector<double> values = psi.evaluate(points);
  long inside = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    CHECK(values[k] == psi(points[k]));
    inside += values[k] < 0.0;
  }
  CHECK(inside > 0);
  CHECK(inside < static_cast<long>(points.size()));
}
