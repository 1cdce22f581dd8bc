#include "mesh/triangulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <numeric>

#include <omp.h>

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

TEST_CASE("min_angle_degrees is the least corner angle of all triangles, on any number of threads", "[mesh]") {
  // A uniform mesh with its points jittered, so the angles spread and many come close to each other.
  FlatMesh mesh = uniform_flat_mesh(1.0, 0.5, 0.004);
  std::srand(5);
  for (Vec2& p : mesh.point) {
    if (p.x <= 0.0 || p.y <= 0.0 || p.x >= 1.0 || p.y >= 0.5) continue;
    p.x += 0.0008 * (static_cast<double>(std::rand()) / RAND_MAX - 0.5);
    p.y += 0.0008 * (static_cast<double>(std::rand()) / RAND_MAX - 0.5);
  }
  double expected = 180.0;  // every corner measured, as the definition reads
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) {
      const Vec2 a = mesh.point[v[(k + 1) % 3]] - mesh.point[v[k]], b = mesh.point[v[(k + 2) % 3]] - mesh.point[v[k]];
      expected = std::min(expected, std::atan2(std::abs(cross(a, b)), dot(a, b)) * 180.0 / M_PI);
    }
  const int threads = omp_get_max_threads();
  for (int n : {1, 2, 3}) {
    omp_set_num_threads(n);
    CHECK(min_angle_degrees(mesh) == expected);
  }
  omp_set_num_threads(threads);
  CHECK(min_angle_degrees(FlatMesh{}) == 180.0);
}
