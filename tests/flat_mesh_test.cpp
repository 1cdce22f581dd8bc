#include "mesh/triangulation.hpp"

#include <catch2/catch.hpp>

#include <numeric>

using namespace curvesmooth;

TEST_CASE("dual cell areas sum to the rectangle's area", "[mesh][identity]") {
  for (double h : {0.1, 0.037, 0.01}) {
    INFO("h = " << h);
    const FlatMesh mesh = uniform_flat_mesh(1.0, 0.75, h);
    const double total = std::accumulate(mesh.dual_area.begin(), mesh.dual_area.end(), 0.0);
    CHECK(total == Approx(0.75).epsilon(1e-12));  // exact up to round-off
    const double triangles = std::accumulate(mesh.area.begin(), mesh.area.end(), 0.0);
    CHECK(triangles == Approx(0.75).epsilon(1e-12));
  }
}

TEST_CASE("the P1 gradient of a linear field is exact on every triangle", "[mesh][identity]") {
  const FlatMesh mesh = uniform_flat_mesh(0.6, 1.0, 0.043);
  std::vector<double> f(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) f[i] = 0.3 - 1.7 * mesh.point[i].x + 2.9 * mesh.point[i].y;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Vec2 g = p1_gradient(mesh, t, f);
    CHECK(g.x == Approx(-1.7).epsilon(1e-10));
    CHECK(g.y == Approx(2.9).epsilon(1e-10));
  }
}

TEST_CASE("hat gradients sum to zero on each triangle (constants have no gradient)", "[mesh][identity]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.08);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const HatGradients g = hat_gradients(mesh, t);
    const Vec2 sum = g[0] + g[1] + g[2];
    CHECK(std::abs(sum.x) + std::abs(sum.y) < 1e-9 * (norm(g[0]) + 1.0));
  }
}

TEST_CASE("the uniform mesh covers the rectangle with well-shaped triangles", "[mesh]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.5, 0.05);
  CHECK(min_angle_degrees(mesh) > 25.0);  // staggered rows: near-equilateral inside, halves at the sides
  for (double a : mesh.area) CHECK(a > 0.0);
  CHECK(mesh.point[mesh.corner[2]].x == 1.0);
  CHECK(mesh.point[mesh.corner[2]].y == 0.5);
}
