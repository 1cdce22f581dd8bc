#include "level_set/signed_distance.hpp"
#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"
#include "solve/first_mesh.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace curvesmooth;

namespace {

Polyline circle(Vec2 centre, double radius, int points) {
  Polyline ring;
  for (int k = 0; k < points; ++k) {
    const double angle = 2.0 * std::acos(-1.0) * k / points;
    ring.push_back({centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)});
  }
  return ring;
}

template <class EdgeVisit>
void for_each_edge(const Delaunay& triangulation, EdgeVisit visit) {
  for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e)
    visit(e->first->vertex(Delaunay::cw(e->second))->info(), e->first->vertex(Delaunay::ccw(e->second))->info(),
          std::sqrt(triangulation.segment(*e).squared_length()));
}

// A disk and, far from it, a speck a little larger than the finest size, on the unit square; the default rule
// (band factor 2, gradation 1.5) at a 1/512 finest size from a 1/32 coarse mesh.
struct Scene {
  const double min_size = 1.0 / 512.0, h0 = 1.0 / 32.0, band_factor = 2.0, gradation = 1.5;
  const Vec2 speck{0.8137, 0.1291};
  const std::vector<Polyline> rings{circle({0.5, 0.5}, 0.25, 400), circle(speck, 0.0015, 8)};
  const SignedDistance psi{rings};
  const GradingRule rule{min_size, (1.0 / band_factor) * (1.0 - 1e-12), 0.5};
  double size_at(double psi0) const { return std::max(min_size, rule.slope * (std::abs(psi0) - rule.margin * min_size)); }
};

}  // namespace

TEST_CASE("the first mesh is graded to the data in one refinement: the halving rule's fixed point, graded, conforming",
          "[adaptive][mesh][grading]") {
  const Scene scene;
  const FirstMesh first = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 1e9);
  const Delaunay& mesh = first.triangulation;
  CHECK(first.floor == scene.min_size);
  std::vector<double> size, data_distance;
  for (auto v = mesh.finite_vertices_begin(); v != mesh.finite_vertices_end(); ++v) {
    const Vec2 p{v->point().x(), v->point().y()};
    CHECK(v->info().psi0 == scene.psi(p));  // exact at every vertex, new ones too (never interpolated)
    CHECK(v->info().size <= scene.size_at(v->info().psi0));  // the rule's size, or the coarse vertex's own below it
    CHECK(v->info().size >= scene.min_size);
    size.push_back(v->info().size);
    data_distance.push_back(std::abs(v->info().psi0));
  }
  // A fixed point of SIZING's halving rule on the data's band: nothing in it is left above the finest size.
  CHECK(halve_sizes_in_band(size, data_distance, scene.band_factor, scene.min_size) <= scene.min_size);
  // Graded: the sizes grow by at most gradation - 1 per unit length along every edge (|psi0| is 1-Lipschitz), so
  // the loop's H-correction has nothing to do; and settled: no edge longer than sqrt(2) of its sizes.
  double steepest = 0.0, longest = 0.0;
  for_each_edge(mesh, [&](const VertexInfo& a, const VertexInfo& b, double length) {
    steepest = std::max(steepest, std::abs(a.size - b.size) / length);
    longest = std::max(longest, normalized_length(length, a.size, b.size));
  });
  CHECK(steepest <= scene.gradation - 1.0);
  CHECK(longest <= std::sqrt(2.0));
  // The speck is seen: a vertex inside it, or within the finest size of it.
  double nearest_to_speck = 1.0;
  for (auto v = mesh.finite_vertices_begin(); v != mesh.finite_vertices_end(); ++v)
    if (distance({v->point().x(), v->point().y()}, scene.speck) < 0.01) nearest_to_speck = std::min(nearest_to_speck, v->info().psi0);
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
  const double vertices = static_cast<double>(mesh.number_of_vertices());
  CHECK(vertices > 0.5 * expected);
  CHECK(vertices < 2.0 * expected);
}

TEST_CASE("over the vertex budget, the first mesh's floor doubles until it fits, down to the coarse mesh",
          "[adaptive][mesh][grading][budget]") {
  const Scene scene;
  const double full = static_cast<double>(graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 1e9).triangulation.number_of_vertices());
  const FirstMesh capped = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 0.5 * full);
  CHECK(capped.floor >= 2.0 * scene.min_size);
  CHECK(capped.floor < scene.h0);
  // The budget reads the sizes' estimate (2 / (sqrt(3) h^2) per unit area), which a conforming mesh meets within a
  // factor of 2 either way.
  CHECK(static_cast<double>(capped.triangulation.number_of_vertices()) <= 2.0 * 0.5 * full);
  for (auto v = capped.triangulation.finite_vertices_begin(); v != capped.triangulation.finite_vertices_end(); ++v)
    CHECK(v->info().size >= capped.floor);
  const std::size_t coarse = uniform_triangulation(1.0, 1.0, scene.h0).number_of_vertices();
  const FirstMesh none = graded_first_mesh(scene.psi, 1.0, 1.0, scene.h0, scene.rule, 10.0);
  CHECK(none.floor >= scene.h0);
  CHECK(none.triangulation.number_of_vertices() == coarse);
}
