#include "level_set/energy.hpp"
#include "level_set/signed_distance.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace curvesmooth;

namespace {

// Brute-force integral of |f| over a triangle of area `area` for the linear f with vertex values f0, f1, f2:
// split the triangle into its four midpoint children recursively. A child where f keeps one sign is
// integrated exactly (|mean| times area); a child at the last level where f changes sign contributes
// area * max|f| / 2, off by at most area * max|f| / 2 (on it 0 <= |f| <= max vertex |f|, f being linear).
// Returns the estimate and accumulates that rigorous error bound.
double brute_abs_integral(double area, double f0, double f1, double f2, int depth, double& error_bound) {
  const bool one_sign = (f0 >= 0 && f1 >= 0 && f2 >= 0) || (f0 <= 0 && f1 <= 0 && f2 <= 0);
  if (one_sign) return area * std::abs(f0 + f1 + f2) / 3.0;
  if (depth == 0) {
    const double top = std::max({std::abs(f0), std::abs(f1), std::abs(f2)});
    error_bound += 0.5 * area * top;
    return 0.5 * area * top;
  }
  const double m01 = 0.5 * (f0 + f1), m12 = 0.5 * (f1 + f2), m20 = 0.5 * (f2 + f0);
  const double quarter = 0.25 * area;
  return brute_abs_integral(quarter, f0, m01, m20, depth - 1, error_bound) +
         brute_abs_integral(quarter, m01, f1, m12, depth - 1, error_bound) +
         brute_abs_integral(quarter, m20, m12, f2, depth - 1, error_bound) +
         brute_abs_integral(quarter, m01, m12, m20, depth - 1, error_bound);
}

// Length of the chord {a x + b y + c = 0} inside [0, w] x [0, h], from the line's crossings of the sides.
double chord_length(double a, double b, double c, double w, double h) {
  std::vector<Vec2> hits;
  auto add = [&](Vec2 p) {
    const double slack = 1e-14;
    if (p.x < -slack || p.x > w + slack || p.y < -slack || p.y > h + slack) return;
    hits.push_back(p);
  };
  if (b != 0.0) {
    add({0.0, -c / b});
    add({w, -(c + a * w) / b});
  }
  if (a != 0.0) {
    add({-c / a, 0.0});
    add({-(c + b * h) / a, h});
  }
  double longest = 0.0;
  for (const Vec2& p : hits)
    for (const Vec2& q : hits) longest = std::max(longest, distance(p, q));
  return longest;
}

std::vector<double> constant(const FlatMesh& mesh, double value) { return std::vector<double>(mesh.vertex_count(), value); }

}  // namespace

TEST_CASE("the integral of |f| over a triangle has the closed forms of linear f", "[energy][analytic]") {
  const double area = 0.37;
  // One sign: |mean| * area.
  CHECK(integral_of_abs_linear(area, 1.0, 2.0, 3.0) == Approx(2.0 * area).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, -1.0, -2.0, -3.0) == Approx(2.0 * area).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, 0.0, 0.0, 0.0) == 0.0);
  // f = (p, -q, -q): the positive part is |T| p^3 / (3 (p + q)^2); with p = q = 1 it is |T| / 12, and
  // int |f| = 2 int f+ - int f = |T| / 6 + |T| / 3 = |T| / 2.
  CHECK(integral_of_abs_linear(area, 1.0, -1.0, -1.0) == Approx(0.5 * area).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, -1.0, 1.0, 1.0) == Approx(0.5 * area).epsilon(1e-14));
  // f = (1, -1, 0): odd under f -> -f with the first two vertices swapped, so each part is |T| / 6.
  CHECK(integral_of_abs_linear(area, 1.0, -1.0, 0.0) == Approx(area / 3.0).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, 0.0, 1.0, -1.0) == Approx(area / 3.0).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, -1.0, 0.0, 1.0) == Approx(area / 3.0).epsilon(1e-14));
  // Vertices exactly 0: f = (0, 0, c) integrates to |c| |T| / 3 whatever the sign of c.
  CHECK(integral_of_abs_linear(area, 0.0, 0.0, 1.5) == Approx(0.5 * area).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, 0.0, -1.5, 0.0) == Approx(0.5 * area).epsilon(1e-14));
  // A zero crossing that almost touches a vertex: (t, -1, -1) -> |T| * 2/3 as t -> 0, finite for tiny t.
  CHECK(integral_of_abs_linear(area, 1e-300, -1.0, -1.0) == Approx(2.0 * area / 3.0).epsilon(1e-14));
  CHECK(integral_of_abs_linear(area, -1e-300, 1.0, 1.0) == Approx(2.0 * area / 3.0).epsilon(1e-14));
}

TEST_CASE("the integral of |f| over a triangle matches brute-force subdivision", "[energy][analytic]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  std::uniform_int_distribution<int> pick(0, 4);
  for (int k = 0; k < 300; ++k) {
    double f[3];
    // Mix in exact zeros and equal values, the cases where a split triangle degenerates.
    for (double& x : f) {
      const int kind = pick(random);
      x = kind == 0 ? 0.0 : kind == 1 ? 1.0 : value(random);
    }
    const double area = 0.5;
    double bound = 0.0;
    const double brute = brute_abs_integral(area, f[0], f[1], f[2], /*depth=*/10, bound);
    INFO("f = " << f[0] << ", " << f[1] << ", " << f[2]);
    // The subdivision's own error bound (see brute_abs_integral: about 2^-depth of the scale) plus round-off.
    CHECK(std::abs(integral_of_abs_linear(area, f[0], f[1], f[2]) - brute) <= bound + 1e-13);
    // Symmetries: any vertex order, f -> -f, and homogeneity of degree one.
    const double reference = integral_of_abs_linear(area, f[0], f[1], f[2]);
    CHECK(integral_of_abs_linear(area, f[2], f[0], f[1]) == Approx(reference).margin(1e-14));
    CHECK(integral_of_abs_linear(area, f[1], f[0], f[2]) == Approx(reference).margin(1e-14));
    CHECK(integral_of_abs_linear(area, -f[0], -f[1], -f[2]) == Approx(reference).margin(1e-14));
    CHECK(integral_of_abs_linear(area, 3.0 * f[0], 3.0 * f[1], 3.0 * f[2]) == Approx(3.0 * reference).margin(1e-13));
  }
}

TEST_CASE("the zero set of a linear field has the exact chord length of its line", "[energy][identity]") {
  // P1 reproduces a linear field exactly, so its zero set is the straight chord: length exact up to round-off.
  const double w = 1.0, h = 0.75;
  const FlatMesh mesh = uniform_flat_mesh(w, h, 0.043);
  struct Line {
    const char* name;
    double a, b, c;
  };
  const double row = mesh.point[mesh.corner[3]].y;  // = h
  for (const Line& line : {Line{"oblique", 0.3, -1.0, 0.4}, Line{"steep", 1.0, 0.07, -0.61},
                           Line{"through a corner", 1.0, 1.0, -1.0}, Line{"across the corner region", 1.0, 1.0, -1.6},
                           Line{"vertical", 1.0, 0.0, -0.5}, Line{"horizontal", 0.0, 1.0, -0.5 * row},
                           Line{"tilted away from the rows", -0.2, 1.0, -0.31}}) {
    INFO(line.name);
    std::vector<double> phi(mesh.vertex_count());
    for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] = line.a * mesh.point[i].x + line.b * mesh.point[i].y + line.c;
    CHECK(zero_length(mesh, phi) == Approx(chord_length(line.a, line.b, line.c, w, h)).epsilon(1e-12));
  }
}

TEST_CASE("a horizontal line through a row of vertices (phi exactly 0 there) is counted once", "[energy][identity]") {
  // Vertex rows of the staggered mesh sit at y = j * dy; phi = y - y_j is exactly 0 on a whole row,
  // so every zero crossing is at a vertex. The length must still be the width, not 0 or twice it.
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.05);
  std::vector<double> rows;
  for (const Vec2& p : mesh.point) rows.push_back(p.y);
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  const double y = rows[rows.size() / 2];
  std::vector<double> phi(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] = mesh.point[i].y - y;
  CHECK(zero_length(mesh, phi) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("the energy of phi = psi0 is the length of the polygon", "[energy][identity]") {
  // phi = psi0 makes the fidelity term vanish identically. Where the polygon's straight edges are the whole
  // zero set in the rectangle (a band whose corners lie outside it), psi0 is linear on every triangle the
  // zero set crosses (the kink of the distance is on the band's mid line, several triangles away), so the
  // P1 zero set is the polygon's part in the rectangle, exact up to round-off.
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.04);
  const std::vector<double> lambda = constant(mesh, 25.0);
  SECTION("a horizontal band") {
    const Polyline band{{-1.0, 0.3}, {2.0, 0.3}, {2.0, 0.7}, {-1.0, 0.7}};
    const std::vector<double> psi0 = SignedDistance({band}).evaluate(mesh.point);
    const Energy e = energy(mesh, psi0, psi0, lambda);
    CHECK(e.fidelity == 0.0);
    CHECK(e.length == Approx(2.0).epsilon(1e-12));  // two chords of the unit width
  }
  SECTION("an oblique band") {
    // Direction (cos 0.4, sin 0.4), half width 0.15 around the centre: both edges cross the left and right sides.
    const Vec2 u{std::cos(0.4), std::sin(0.4)}, n{-std::sin(0.4), std::cos(0.4)}, c{0.5, 0.5};
    const Polyline band{c - 3.0 * u - 0.15 * n, c + 3.0 * u - 0.15 * n, c + 3.0 * u + 0.15 * n, c - 3.0 * u + 0.15 * n};
    const std::vector<double> psi0 = SignedDistance({band}).evaluate(mesh.point);
    const Energy e = energy(mesh, psi0, psi0, lambda);
    CHECK(e.fidelity == 0.0);
    // Each edge line n.(x - c) = +-0.15 crosses x = 0 and x = 1 (|0.5 tan 0.4| + 0.15 / cos 0.4 < 0.5), so
    // its chord is 1 / cos 0.4 long.
    CHECK(e.length == Approx(2.0 / std::cos(0.4)).epsilon(1e-12));
  }
  SECTION("any polygon: the fidelity vanishes, the length is the P1 zero set's") {
    const Polyline noisy = synthetic::radial_noise(synthetic::circle({0.5, 0.5}, 0.3, 80), {0.5, 0.5}, 0.02, 3);
    const std::vector<double> psi0 = SignedDistance({noisy}).evaluate(mesh.point);
    const Energy e = energy(mesh, psi0, psi0, lambda);
    CHECK(e.fidelity == 0.0);
    CHECK(e.length == Approx(zero_length(mesh, psi0)).epsilon(1e-15));
    CHECK(e.total() == e.length);
  }
}

TEST_CASE("the fidelity of a constant offset is lambda times the offset times the area", "[energy][identity]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.6, 0.05);
  std::vector<double> psi0(mesh.vertex_count()), phi(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    psi0[i] = std::hypot(mesh.point[i].x - 0.4, mesh.point[i].y - 0.3) - 0.2;
    phi[i] = psi0[i] + 0.01;
  }
  const std::vector<double> lambda = constant(mesh, 30.0);
  CHECK(energy(mesh, phi, psi0, lambda).fidelity == Approx(30.0 * 0.01 * 0.6).epsilon(1e-12));
  // The lumped functional agrees on a constant offset (dual areas sum to the rectangle's area).
  const double tv_fidelity = total_variation_energy(mesh, phi, psi0, lambda, 0.0) -
                             total_variation_energy(mesh, phi, phi, lambda, 0.0);
  CHECK(tv_fidelity == Approx(30.0 * 0.01 * 0.6).epsilon(1e-12));
}

TEST_CASE("the energy on a team is the serial sum, bit for bit, on any number of threads", "[energy][threads]") {
  // 80 000 triangles, above the size where the terms go to the team; the fidelity's terms are summed in triangle
  // order whatever the team, so the bits are those of one thread's loop, written out here.
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.005);
  REQUIRE(mesh.triangle_count() > (1 << 14));
  const Polyline noisy = synthetic::radial_noise(synthetic::circle({0.5, 0.5}, 0.3, 200), {0.5, 0.5}, 0.02, 5);
  const std::vector<double> psi0 = SignedDistance({noisy}).evaluate(mesh.point);
  std::vector<double> phi(psi0), lambda(mesh.vertex_count());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> offset(-0.01, 0.01), weight(20.0, 40.0);
  for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] += offset(random), lambda[i] = weight(random);
  double serial = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    serial += (lambda[v[0]] + lambda[v[1]] + lambda[v[2]]) / 3.0 *
              integral_of_abs_linear(mesh.area[t], phi[v[0]] - psi0[v[0]], phi[v[1]] - psi0[v[1]],
                                     phi[v[2]] - psi0[v[2]]);
  }
  const int team = omp_get_max_threads();
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const Energy e = energy(mesh, phi, psi0, lambda);
    CHECK(e.fidelity == serial);
    CHECK(e.length == zero_length(mesh, phi));
  }
  omp_set_num_threads(team);
}
