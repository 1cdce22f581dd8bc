#include "geometry/rings.hpp"
#include "level_set/energy.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <omp.h>

using namespace curvesmooth;

namespace {

using Field = std::function<double(Vec2)>;

std::vector<double> sample(const FlatMesh& mesh, const Field& f) {
  std::vector<double> phi(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] = f(mesh.point[i]);
  return phi;
}

Field disk(Vec2 c, double r) {
  return [=](Vec2 p) { return distance(p, c) - r; };
}

double longest_edge(const FlatMesh& mesh) {
  double longest = 0.0;
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, distance(mesh.point[v[k]], mesh.point[v[(k + 1) % 3]]));
  return longest;
}

// Area of {phi < 0} for the P1 phi, each triangle clipped exactly: the independent reference the rings'
// shoelace areas must add up to (outer rings counted positive, holes negative).
double area_below_zero(const FlatMesh& mesh, const std::vector<double>& phi) {
  double total = 0.0;
  for (const TriangleVertices& v : mesh.triangle) {
    std::vector<Vec2> clipped;
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      if (phi[a] < 0.0) clipped.push_back(mesh.point[a]);
      if ((phi[a] < 0.0) != (phi[b] < 0.0)) {
        const double t = phi[a] / (phi[a] - phi[b]);
        clipped.push_back(mesh.point[a] + t * (mesh.point[b] - mesh.point[a]));
      }
    }
    if (clipped.size() >= 3) total += 0.5 * twice_signed_area(clipped);
  }
  return total;
}

bool on_rectangle_side(Vec2 p, const FlatMesh& mesh) {
  const double tol = 1e-12;
  return std::abs(p.x) <= tol || std::abs(p.y) <= tol || std::abs(p.x - mesh.width) <= tol ||
         std::abs(p.y - mesh.height) <= tol;
}

// Every ring is a closed loop of the zero set: consecutive points (back -> front included) are either the
// two crossings of one triangle, so at most one edge length apart, or a step along the rectangle's sides.
// Together the rings bound {phi < 0} exactly, so their signed areas add up to its area.
void check_rings_bound_the_inside(const FlatMesh& mesh, const std::vector<double>& phi,
                                  const std::vector<Polyline>& rings) {
  const double step = longest_edge(mesh) * (1.0 + 1e-12);
  for (const Polyline& ring : rings) {
    REQUIRE(ring.size() >= 3);
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      const bool along_side = on_rectangle_side(a, mesh) && on_rectangle_side(b, mesh) &&
                              (std::abs(a.x - b.x) <= 1e-12 || std::abs(a.y - b.y) <= 1e-12);
      INFO("ring point " << k << " (" << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y << ")");
      CHECK((along_side || distance(a, b) <= step));
    }
  }
  double signed_sum = 0.0;
  for (const Polyline& ring : rings) signed_sum += 0.5 * twice_signed_area(ring);
  CHECK(signed_sum == Approx(area_below_zero(mesh, phi)).margin(1e-12));  // same polygons, round-off apart
}

double ring_length_inside(const Polyline& ring, const FlatMesh& mesh) {
  double length = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
    const bool along_side = on_rectangle_side(a, mesh) && on_rectangle_side(b, mesh) &&
                            (std::abs(a.x - b.x) <= 1e-12 || std::abs(a.y - b.y) <= 1e-12);
    if (!along_side) length += distance(a, b);
  }
  return length;
}

bool has_point(const Polyline& ring, Vec2 p) {
  return std::any_of(ring.begin(), ring.end(), [&](Vec2 q) { return distance(p, q) < 1e-12; });
}

// Interpolation error of phi = |x - c| - r on a triangle of diameter h crossed by the circle: the Hessian
// of the distance has norm 1 / |x - c| <= 1 / (r - h), so |I phi - phi| <= h^2 / (2 (r - h)) there, and the
// P1 zero set lies within that distance of the circle (|grad phi| = 1).
double circle_band(double h, double r) { return h * h / (2.0 * (r - h)); }

}  // namespace

TEST_CASE("a disk gives one closed ring with positive area", "[contour][orientation]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.04);
  const double r = 0.27;
  const std::vector<double> phi = sample(mesh, disk({0.47, 0.52}, r));
  const std::vector<Polyline> rings = zero_contour(mesh, phi);
  REQUIRE(rings.size() == 1);
  check_rings_bound_the_inside(mesh, phi, rings);
  const double band = circle_band(longest_edge(mesh), r);
  for (const Vec2& p : rings[0]) CHECK(std::abs(distance(p, {0.47, 0.52}) - r) <= band);
  // Area within the band times the perimeter of the exact disk's.
  CHECK(0.5 * twice_signed_area(rings[0]) == Approx(M_PI * r * r).margin(2.0 * M_PI * r * band));
  CHECK(ring_length_inside(rings[0], mesh) == Approx(zero_length(mesh, phi)).epsilon(1e-12));
}

TEST_CASE("an annulus gives an outer ring and a hole of negative area", "[contour][orientation]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.04);
  const Vec2 c{0.5, 0.5};
  const double outer = 0.4, inner = 0.18;
  const std::vector<double> phi = sample(mesh, [&](Vec2 p) { return std::abs(distance(p, c) - 0.29) - 0.11; });
  const std::vector<Polyline> rings = zero_contour(mesh, phi);
  REQUIRE(rings.size() == 2);
  check_rings_bound_the_inside(mesh, phi, rings);
  const Polyline& out = twice_signed_area(rings[0]) > 0 ? rings[0] : rings[1];
  const Polyline& hole = twice_signed_area(rings[0]) > 0 ? rings[1] : rings[0];
  const double h = longest_edge(mesh);
  CHECK(0.5 * twice_signed_area(out) == Approx(M_PI * outer * outer).margin(2.0 * M_PI * outer * circle_band(h, outer)));
  // The hole's inside lies on its left going clockwise: negative area, magnitude the inner disk's.
  CHECK(0.5 * twice_signed_area(hole) == Approx(-M_PI * inner * inner).margin(2.0 * M_PI * inner * circle_band(h, inner)));
  CHECK(point_in_ring(c, hole));
  CHECK(point_in_ring(hole.front(), out));
}

TEST_CASE("two disks give two positive rings", "[contour][orientation]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.6, 0.03);
  const Field left = disk({0.25, 0.3}, 0.15), right = disk({0.72, 0.3}, 0.2);
  const std::vector<double> phi = sample(mesh, [&](Vec2 p) { return std::min(left(p), right(p)); });
  const std::vector<Polyline> rings = zero_contour(mesh, phi);
  REQUIRE(rings.size() == 2);
  check_rings_bound_the_inside(mesh, phi, rings);
  for (const Polyline& ring : rings) CHECK(twice_signed_area(ring) > 0.0);
}

TEST_CASE("a shape cut by the rectangle is closed along its sides and through its corners", "[contour][boundary]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.8, 0.04);
  const double w = mesh.width, h = mesh.height;
  SECTION("a half disk on the left side") {
    const double r = 0.3;
    const std::vector<double> phi = sample(mesh, disk({0.0, 0.4}, r));
    const std::vector<Polyline> rings = zero_contour(mesh, phi);
    REQUIRE(rings.size() == 1);
    check_rings_bound_the_inside(mesh, phi, rings);
    const double band = circle_band(longest_edge(mesh), r);
    CHECK(0.5 * twice_signed_area(rings[0]) == Approx(0.5 * M_PI * r * r).margin(M_PI * r * band));
  }
  SECTION("a quarter disk around a corner passes through the corner") {
    for (int corner = 0; corner < 4; ++corner) {
      INFO("corner " << corner);
      const Vec2 c = mesh.point[mesh.corner[corner]];
      const double r = 0.35;
      const std::vector<double> phi = sample(mesh, disk(c, r));
      const std::vector<Polyline> rings = zero_contour(mesh, phi);
      REQUIRE(rings.size() == 1);
      check_rings_bound_the_inside(mesh, phi, rings);
      CHECK(has_point(rings[0], c));
      const double band = circle_band(longest_edge(mesh), r);
      CHECK(0.5 * twice_signed_area(rings[0]) == Approx(0.25 * M_PI * r * r).margin(0.5 * M_PI * r * band));
    }
  }
  SECTION("a half-plane below a line is a polygon with the two bottom corners") {
    // Linear phi: the P1 zero set is the line itself, so the area is exact up to round-off.
    const std::vector<double> phi = sample(mesh, [](Vec2 p) { return p.y - 0.3 - 0.1 * p.x; });
    const std::vector<Polyline> rings = zero_contour(mesh, phi);
    REQUIRE(rings.size() == 1);
    check_rings_bound_the_inside(mesh, phi, rings);
    CHECK(has_point(rings[0], {0.0, 0.0}));
    CHECK(has_point(rings[0], {w, 0.0}));
    CHECK(0.5 * twice_signed_area(rings[0]) == Approx(0.35 * w).epsilon(1e-12));
  }
  SECTION("two bands along opposite sides are two rings") {
    // phi = 0.3 - |y - h/2|: kink on the mid line, far from the zero set, so both chords are exact.
    const std::vector<double> phi = sample(mesh, [&](Vec2 p) { return 0.3 - std::abs(p.y - 0.5 * h); });
    const std::vector<Polyline> rings = zero_contour(mesh, phi);
    REQUIRE(rings.size() == 2);
    check_rings_bound_the_inside(mesh, phi, rings);
    for (const Polyline& ring : rings) CHECK(0.5 * twice_signed_area(ring) == Approx((0.5 * h - 0.3) * w).epsilon(1e-12));
  }
  SECTION("the rectangle minus a disk is the rectangle's ring and a hole") {
    const Vec2 c{0.6, 0.35};
    const double r = 0.2;
    const std::vector<double> phi = sample(mesh, [&](Vec2 p) { return r - distance(p, c); });
    const std::vector<Polyline> rings = zero_contour(mesh, phi);
    REQUIRE(rings.size() == 2);
    check_rings_bound_the_inside(mesh, phi, rings);
    const Polyline& out = twice_signed_area(rings[0]) > 0 ? rings[0] : rings[1];
    CHECK(0.5 * twice_signed_area(out) == Approx(w * h).epsilon(1e-12));
  }
}

TEST_CASE("phi < 0 everywhere gives the rectangle as one outer ring", "[contour][boundary]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.7, 0.05);
  const std::vector<double> phi(mesh.vertex_count(), -0.5);
  const std::vector<Polyline> rings = zero_contour(mesh, phi);
  REQUIRE(rings.size() == 1);
  CHECK(0.5 * twice_signed_area(rings[0]) == Approx(0.7).epsilon(1e-12));
  for (int c = 0; c < 4; ++c) CHECK(has_point(rings[0], mesh.point[mesh.corner[c]]));
  CHECK(zero_contour(mesh, std::vector<double>(mesh.vertex_count(), 0.5)).empty());
}

TEST_CASE("phi exactly 0 at vertices does not break a ring", "[contour][degenerate]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.04);
  SECTION("a disk with the vertices nearest the circle snapped to 0") {
    const double r = 0.3, h = longest_edge(mesh);
    std::vector<double> phi = sample(mesh, disk({0.5, 0.5}, r));
    int snapped = 0;
    for (double& value : phi)
      if (std::abs(value) < 0.25 * h) value = 0.0, ++snapped;
    REQUIRE(snapped > 10);
    const std::vector<Polyline> rings = zero_contour(mesh, phi);
    REQUIRE(rings.size() == 1);
    check_rings_bound_the_inside(mesh, phi, rings);
  }
  SECTION("a row of vertices at exactly 0 across the rectangle") {
    std::vector<double> rows;
    for (const Vec2& p : mesh.point) rows.push_back(p.y);
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    const double y = rows[rows.size() / 2];
    const std::vector<double> phi = sample(mesh, [&](Vec2 p) { return p.y - y; });
    const std::vector<Polyline> rings = zero_contour(mesh, phi);
    REQUIRE(rings.size() == 1);
    check_rings_bound_the_inside(mesh, phi, rings);
    CHECK(0.5 * twice_signed_area(rings[0]) == Approx(y).epsilon(1e-12));
  }
  SECTION("random fields with many exact zeros, on the sides too") {
    std::mt19937 random(5);
    std::uniform_int_distribution<int> pick(-1, 1);
    std::uniform_real_distribution<double> smooth(-1.0, 1.0);
    const FlatMesh coarse = uniform_flat_mesh(1.0, 0.8, 0.1);
    for (int trial = 0; trial < 50; ++trial) {
      INFO("trial " << trial);
      // Half the trials take values in {-1, 0, 1} (many zeros, saddles); half a smooth field with snapped zeros.
      const double a = smooth(random), b = smooth(random), c = smooth(random);
      std::vector<double> phi(coarse.vertex_count());
      for (int i = 0; i < coarse.vertex_count(); ++i) {
        const Vec2 p = coarse.point[i];
        if (trial % 2 == 0) {
          phi[i] = pick(random);
        } else {
          phi[i] = std::sin(7.0 * a * p.x + 5.0 * b * p.y) + 0.5 * c;
          if (std::abs(phi[i]) < 0.2) phi[i] = 0.0;
        }
      }
      check_rings_bound_the_inside(coarse, phi, zero_contour(coarse, phi));
    }
  }
}

TEST_CASE("the zero set length of a clean circle converges to 2 pi r at second order", "[contour][convergence]") {
  // phi = |x - c| - r sampled at the vertices. The P1 zero set deviates from the circle by the
  // interpolation error O(h^2 / r) (see circle_band) and its segments chord the arc with a length
  // deficit O(h^2 / r^2) per unit length, so |L_h - 2 pi r| = C h^2 + O(h^3). Both effects have one sign:
  // the distance is convex, so I phi >= phi and the P1 disk lies inside the true one, and chords are
  // shorter than arcs. C is an average over the many triangles the circle crosses, close to the same on
  // each mesh, so the observed order log(e(h) / e(h/4)) / log 4 is 2 up to that averaging and the O(h^3)
  // term; 1.8 leaves room for them and still rules out first order (a sign or stitching error costs O(h)).
  // Several centres are averaged so one lucky alignment of circle and mesh cannot decide.
  const double r = 0.3;
  const double sizes[3] = {0.04, 0.02, 0.01};
  double error[3] = {0.0, 0.0, 0.0};
  const Vec2 centres[3] = {{0.5, 0.5}, {0.473, 0.518}, {0.531, 0.461}};
  for (int m = 0; m < 3; ++m) {
    const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, sizes[m]);
    for (const Vec2& c : centres) {
      const std::vector<double> phi = sample(mesh, disk(c, r));
      const std::vector<Polyline> rings = zero_contour(mesh, phi);
      REQUIRE(rings.size() == 1);
      double length = 0.0;
      for (std::size_t k = 0; k < rings[0].size(); ++k) length += distance(rings[0][k], rings[0][(k + 1) % rings[0].size()]);
      CHECK(length < 2.0 * M_PI * r);  // the one-signed deficit argued above
      error[m] += std::abs(length - 2.0 * M_PI * r) / 3.0;
    }
  }
  const double order_fine = std::log(error[1] / error[2]) / std::log(2.0);
  const double order = std::log(error[0] / error[2]) / std::log(4.0);
  INFO("errors " << error[0] << " " << error[1] << " " << error[2] << "; order h->h/4 " << order
                 << ", h/2->h/4 " << order_fine);
  CHECK(order >= 1.8);
  CHECK(order_fine >= 1.8);
  CHECK(order <= 2.3);  // above 2 would mean the error is not the smooth h^2 term we argued
}

TEST_CASE("zero_segments: each sign-changing triangle's segment, in triangle order, on any number of threads",
          "[contour]") {
  // Over 2^14 triangles, so that the walk is split between threads; many small rings.
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.004);
  REQUIRE(mesh.triangle_count() > (1 << 14));
  std::vector<double> phi;
  for (const Vec2& p : mesh.point) phi.push_back(std::sin(40.0 * p.x) * std::sin(37.0 * p.y) - 0.2);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const ZeroSegments one = zero_segments(mesh, phi);
  // One segment per triangle whose corners' signs differ, counted directly.
  std::size_t crossing = 0;
  for (const TriangleVertices& v : mesh.triangle) {
    const int inside = (phi[v[0]] < 0.0) + (phi[v[1]] < 0.0) + (phi[v[2]] < 0.0);
    crossing += inside == 1 || inside == 2;
  }
  CHECK(one.a.size() == crossing);
  CHECK(one.b.size() == crossing);
  auto same_bits = [](const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
    return p.size() == q.size() && std::equal(p.begin(), p.end(), q.begin(), [](Vec2 u, Vec2 w) {
             return u.x == w.x && u.y == w.y;
           });
  };
  for (int n : {2, 3}) {
    omp_set_num_threads(n);
    const ZeroSegments many = zero_segments(mesh, phi);
    CHECK(same_bits(one.a, many.a));
    CHECK(same_bits(one.b, many.b));
  }
  omp_set_num_threads(threads);
}
