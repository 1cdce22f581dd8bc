#include "level_set/signed_distance.hpp"
#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"
#include "solve/first_mesh.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <omp.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

using namespace curvesmooth;

namespace {

// Each edge of the mesh once (from the triangle that has it as a -> b with a < b, or as its only triangle).
template <class EdgeVisit>
void for_each_edge(const FlatMesh& mesh, EdgeVisit visit) {
  std::map<std::pair<int, int>, int> count;
  for (const TriangleVertices& t : mesh.triangle)
    for (int k = 0; k < 3; ++k) ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  for (const auto& [edge, triangles] : count) visit(edge.first, edge.second, triangles);
}


// A disk and, far from it, a speck a little larger than the finest size, on the unit square; the default rule
// (band factor 2, gradation 1.5) at a 1/512 finest size from a 1/32 coarse mesh.
struct Scene {
  explicit Scene(double finest = 1.0 / 512.0) : min_size(finest) {}
  const double min_size, h0 = 1.0 / 32.0, band_factor = 2.0, gradation = 1.5;
  const Vec2 speck{0.8137, 0.1291};
  const std::vector<Polyline> rings{synthetic::circle({0.5, 0.5}, 0.25, 400), synthetic::circle(speck, 0.0015, 8)};
  const SignedDistance psi{rings};
  const GradingRule rule{FinestSize::uniform(min_size), (1.0 / band_factor) * (1.0 - 1e-12), 0.5};
  double size_at(double psi0) const { return std::max(min_size, rule.slope * (std::abs(psi0) - rule.margin * min_size)); }
};

}  // namespace

TEST_CASE("the first mesh is graded to the data in one refinement: the halving rule's fixed point, graded, conforming",
          "[adaptive][mesh][grading]") {
  const Scene scene;
  const FirstMesh first = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 1e9);
  const FlatMesh& mesh = first.mesh;
  CHECK(first.floor == scene.min_size);
  std::vector<double> data_distance;
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    CHECK(first.psi0[i] == scene.psi(mesh.point[i]));  // exact at every vertex, new ones too (never interpolated)
    CHECK(first.size[i] <= scene.size_at(first.psi0[i]));  // the rule's size, or the coarse vertex's own below it
    CHECK(first.size[i] >= scene.min_size);
    data_distance.push_back(std::abs(first.psi0[i]));
  }
  // A fixed point of SIZING's halving rule on the data's band: nothing in it is left above the finest size.
  std::vector<double> size = first.size;
  CHECK(halve_sizes_in_band(size, data_distance, scene.band_factor, scene.rule.finest, mesh.point) <= scene.min_size);
  // Conforming: every edge inside the square has two triangles, every edge on a side one; the triangles tile the
  // square. Graded: the sizes grow by at most gradation - 1 per unit length along every edge (|psi0| is
  // 1-Lipschitz), so the loop's H-correction has nothing to do.
  double steepest = 0.0, area = 0.0;
  for_each_edge(mesh, [&](int a, int b, int triangles) {
    const Vec2 p = mesh.point[a], q = mesh.point[b];
    const bool side = (p.x == q.x && (p.x == 0.0 || p.x == 1.0)) || (p.y == q.y && (p.y == 0.0 || p.y == 1.0));
    CHECK(triangles == (side ? 1 : 2));
    steepest = std::max(steepest, std::abs(first.size[a] - first.size[b]) / distance(p, q));
  });
  for (double a : mesh.area) area += a;
  CHECK(area == Approx(1.0).epsilon(1e-12));
  CHECK(steepest <= scene.gradation - 1.0);
  // In the finest band, where the sizes are uniform, REFINE's rule holds: no edge longer than sqrt(2) of its size
  // (a leaf is split when its longest edge is, there; a closure's edges are halves of the leaf's or medians, no
  // longer than its longest).
  double longest_in_band = 0.0;
  int band_triangles = 0;
  for (const TriangleVertices& t : mesh.triangle) {
    if (first.size[t[0]] != scene.min_size || first.size[t[1]] != scene.min_size || first.size[t[2]] != scene.min_size)
      continue;
    ++band_triangles;
    for (int k = 0; k < 3; ++k)
      longest_in_band =
          std::max(longest_in_band, distance(mesh.point[t[k]], mesh.point[t[(k + 1) % 3]]) / scene.min_size);
  }
  CHECK(band_triangles > 1000);
  CHECK(longest_in_band <= std::sqrt(2.0) * (1.0 + 1e-9));
  // The speck is seen: a vertex inside it, or within the finest size of it.
  double nearest_to_speck = 1.0;
  for (int i = 0; i < mesh.vertex_count(); ++i)
    if (distance(mesh.point[i], scene.speck) < 0.01) nearest_to_speck = std::min(nearest_to_speck, first.psi0[i]);
  CHECK(nearest_to_speck < scene.min_size);
  // As many vertices as the size field asks for: an equilateral mesh has 2 / (sqrt(3) h^2) per unit area, and edges
  // within [1/sqrt(2), sqrt(2)] of their size allow half to twice that (quadrature on a 1024^2 grid).
  double expected = 0.0;
  const int n = 1024;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double h = std::min(scene.h0, scene.size_at(scene.psi({(i + 0.5) / n, (j + 0.5) / n})));
      expected += 2.0 / (std::sqrt(3.0) * h * h) / (static_cast<double>(n) * n);
    }
  const double vertices = static_cast<double>(mesh.vertex_count());
  CHECK(vertices > 0.5 * expected);
  CHECK(vertices < 2.0 * expected);
}

TEST_CASE("over the vertex budget, the first mesh's floor doubles until it fits, down to the coarse mesh",
          "[adaptive][mesh][grading][budget]") {
  const Scene scene;
  const double full = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 1e9).mesh.vertex_count();
  const FirstMesh capped = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 0.5 * full);
  CHECK(capped.floor >= 2.0 * scene.min_size);
  CHECK(capped.floor < scene.h0);
  // The budget reads the sizes' estimate (2 / (sqrt(3) h^2) per unit area), which a conforming mesh meets within a
  // factor of 2 either way.
  CHECK(capped.mesh.vertex_count() <= 2.0 * 0.5 * full);
  for (double size : capped.size) CHECK(size >= capped.floor);
  const std::size_t coarse = uniform_triangulation(1.0, 1.0, scene.h0).number_of_vertices();
  const FirstMesh none = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 10.0);
  CHECK(none.floor >= scene.h0);
  CHECK(static_cast<std::size_t>(none.mesh.vertex_count()) == coarse);
}

// A strip 1/64 high: its coarse triangles (h0 1/32) are 1/32 wide and 1/64 high, far from equilateral. A triangle
// splitting only once all three of its edges were long (without the side ratio) left the band at twice the finest
// size there; REFINE's rule, no edge above sqrt(2) of its size where the sizes are uniform, holds on this lattice
// too.
TEST_CASE("the first mesh holds REFINE's edge rule in the band on a lattice far from equilateral",
          "[adaptive][mesh][grading]") {
  const double height = 1.0 / 64.0, min_size = height / 4.0, h0 = 1.0 / 32.0;
  const SignedDistance psi{{{{0.5, -1.0}, {0.6, -1.0}, {0.6, 1.0}, {0.5, 1.0}}}};  // a band across the strip
  const GradingRule rule{FinestSize::uniform(min_size), 0.5 * (1.0 - 1e-12), 0.5};
  const FirstMesh first = graded_first_mesh(psi, 1.0, height, h0, rule, 1e9);
  const FlatMesh& mesh = first.mesh;
  double longest = 0.0;
  int band_triangles = 0;
  for (const TriangleVertices& t : mesh.triangle) {
    if (first.size[t[0]] != min_size || first.size[t[1]] != min_size || first.size[t[2]] != min_size) continue;
    ++band_triangles;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, distance(mesh.point[t[k]], mesh.point[t[(k + 1) % 3]]) / min_size);
  }
  CHECK(band_triangles > 10);
  CHECK(longest <= std::sqrt(2.0) * (1.0 + 1e-9));
}

// The refinement judges a pass's nodes on all threads, closes the leaves on all threads and numbers the vertices by
// counting passes on all threads (mesh/red_green.cpp, mesh/hilbert_order.cpp): on a mesh large enough for each of
// those to split, the same arrays on any number of threads.
TEST_CASE("the first mesh is the same bits on one, two and three threads", "[adaptive][mesh][determinism]") {
  const Scene scene(1.0 / 8192.0);
  const int team = omp_get_max_threads();
  std::vector<FirstMesh> meshes;
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    meshes.push_back(graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 1e9));
  }
  omp_set_num_threads(team);
  REQUIRE(meshes[0].mesh.vertex_count() > (1 << 17));  // passes of more than a block of nodes each
  for (std::size_t k = 1; k < meshes.size(); ++k) {
    const FirstMesh& a = meshes[0];
    const FirstMesh& b = meshes[k];
    REQUIRE(a.mesh.vertex_count() == b.mesh.vertex_count());
    CHECK(a.mesh.triangle == b.mesh.triangle);
    CHECK(std::equal(a.mesh.point.begin(), a.mesh.point.end(), b.mesh.point.begin(),
                     [](Vec2 p, Vec2 q) { return p.x == q.x && p.y == q.y; }));
    CHECK(a.size == b.size);
    CHECK(a.psi0 == b.psi0);
    CHECK(a.mesh.area == b.mesh.area);
    CHECK(a.mesh.dual_area == b.mesh.dual_area);
    CHECK(a.mesh.corner == b.mesh.corner);
  }
}
