#include "geometry/polyline.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using curvesmooth::EvenOddRule;
using curvesmooth::Polyline;
using curvesmooth::Vec2;

namespace {

// The winding number by the rule's definition, over every edge of every ring: a ray from p towards +x, each edge
// with a.y <= p.y < b.y (after ordering its ends by y) crossing to the right of p counting +1 when the ring runs
// up it and -1 when down. The same crossing formula, so the two agree bit for bit at points on an edge.
int winding_of_every_edge(const std::vector<Polyline>& rings, Vec2 p) {
  int winding = 0;
  for (const Polyline& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      if (a.y == b.y) continue;
      const int rising = a.y < b.y ? 1 : -1;
      if (a.y > b.y) std::swap(a, b);
      if (p.y < a.y || p.y >= b.y) continue;
      const double t = (p.y - a.y) / (b.y - a.y);
      if (a.x + t * (b.x - a.x) > p.x) winding += rising;
    }
  return winding;
}

// A ring of n points around (cx, cy), its radius wobbling, turning counterclockwise (or clockwise: a hole).
Polyline wobbly_ring(double cx, double cy, double radius, int n, bool clockwise, std::mt19937& random) {
  std::uniform_real_distribution<double> wobble(0.7, 1.3);
  Polyline ring;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * M_PI * (clockwise ? n - k : k) / n;
    const double r = radius * wobble(random);
    ring.push_back({cx + r * std::cos(angle), cy + r * std::sin(angle)});
  }
  return ring;
}

}  // namespace

TEST_CASE("EvenOddRule's winding is the count over every edge, at random points, on vertices and on edges",
          "[even_odd_rule]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Overlapping rings with holes, long and short edges, and a pixel staircase (vertical edges of one height and
  // horizontal ones, which the rule skips): slabs that list many edges and edges that span many slabs.
  std::vector<Polyline> rings;
  for (int k = 0; k < 12; ++k) {
    const double cx = unit(random), cy = unit(random), radius = 0.05 + 0.2 * unit(random);
    rings.push_back(wobbly_ring(cx, cy, radius, 3 + static_cast<int>(400 * unit(random)), k % 3 == 2, random));
  }
  Polyline staircase;
  for (int k = 0; k < 20; ++k) staircase.push_back({0.3 + 0.01 * k, 0.2 + 0.01 * k}), staircase.push_back({0.31 + 0.01 * k, 0.2 + 0.01 * k});
  staircase.push_back({0.6, 0.1});
  rings.push_back(staircase);
  const EvenOddRule rule(rings);

  std::vector<Vec2> points;
  for (int k = 0; k < 20000; ++k) points.push_back({1.4 * unit(random) - 0.2, 1.4 * unit(random) - 0.2});
  for (const Polyline& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      points.push_back(a);                                        // a vertex: the half-open rule counts it once
      points.push_back({a.x + 0.5 * (b.x - a.x), a.y + 0.5 * (b.y - a.y)});  // on an edge
      points.push_back({a.x - 1e-12, a.y});                       // just left of a vertex
    }
  int nonzero = 0;
  for (const Vec2 p : points) {
    const int expected = winding_of_every_edge(rings, p);
    INFO("at (" << p.x << ", " << p.y << ")");
    REQUIRE(rule.winding(p) == expected);
    REQUIRE(rule.inside(p) == (expected % 2 != 0));
    if (expected != 0) ++nonzero;
  }
  CHECK(nonzero > 1000);  // the points do probe the inside, not only the empty plane around the rings
}

TEST_CASE("EvenOddRule counts a crossing that rounding puts past the edge's right end", "[even_odd_rule]") {
  // On this edge (found by a random search), just below its top, b.x - a.x rounds up and the crossing's x comes out
  // at -1.49e-8, right of both ends (b.x = -1.82e-8): a query at x = b.x counts it. A slab that stopped at the
  // ends' largest x would not.
  const Vec2 a{-129950025.23591354, -0.35135270915631589}, b{-1.8231763575816897e-08, 0.36896982367224551};
  const Polyline ring{a, b, {-2e8, 0.5}};
  const Vec2 p{b.x, 0.36896982367224546};
  REQUIRE(winding_of_every_edge({ring}, p) == 1);  // the case this test is for
  CHECK(EvenOddRule({ring}).winding(p) == 1);
}

TEST_CASE("EvenOddRule with a few tall edges, huge coordinates and non-finite queries", "[even_odd_rule]") {
  // Four tall edges: one slab per two edges, fewer than the heights ask for.
  const std::vector<Polyline> square{Polyline{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}};
  const EvenOddRule rule(square);
  for (const Vec2 p : {Vec2{0.5, 0.5}, Vec2{0.5, 0.999}, Vec2{1.5, 0.5}, Vec2{-0.5, 0.0}, Vec2{0.5, 1.0}})
    CHECK(rule.winding(p) == winding_of_every_edge(square, p));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK(rule.winding({0.5, nan}) == 0);
  CHECK(rule.winding({0.5, inf}) == 0);
  CHECK(rule.winding({0.5, -inf}) == 0);
  CHECK(rule.winding({nan, 0.5}) == winding_of_every_edge(square, {nan, 0.5}));
  // An extent that overflows (hi - lo = inf): one slab, the same counts.
  const std::vector<Polyline> huge{Polyline{{0.0, -1e308}, {1.0, -1e308}, {1.0, 1e308}, {0.0, 1e308}}};
  const EvenOddRule wide(huge);
  for (const Vec2 p : {Vec2{0.5, 0.0}, Vec2{2.0, 0.0}, Vec2{0.5, 1e307}, Vec2{0.5, -1e308}})
    CHECK(wide.winding(p) == winding_of_every_edge(huge, p));
}

TEST_CASE("EvenOddRule with no crossing edge is outside everywhere", "[even_odd_rule]") {
  const EvenOddRule none({});
  CHECK(none.winding({0.5, 0.5}) == 0);
  const EvenOddRule flat({Polyline{{0.0, 0.5}, {1.0, 0.5}}});  // horizontal edges only
  CHECK(flat.winding({0.5, 0.5}) == 0);
  CHECK_FALSE(flat.inside({-1.0, 0.5}));
}
