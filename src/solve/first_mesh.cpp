#include "solve/first_mesh.hpp"

#include "mesh/flat_mesh.hpp"
#include "mesh/refine.hpp"
#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

namespace {

// The vertex count the sizes ask for, as the loop's budget reads it (SPEC.md section 5, "Vertex budget"), with each
// vertex's density over a third of each of its triangles.
double vertices_asked_for(const Delaunay& triangulation) {
  double total = 0.0;
  for (auto f = triangulation.finite_faces_begin(); f != triangulation.finite_faces_end(); ++f) {
    const double area = std::abs(triangulation.triangle(f).area());
    for (int k = 0; k < 3; ++k) total += equilateral_vertices(area / 3.0, f->vertex(k)->info().size);
  }
  return total;
}

}  // namespace

FirstMesh graded_first_mesh(const SignedDistance& psi, double width, double height, double h0, const GradingRule& rule,
                            double max_vertices) {
  Delaunay coarse = uniform_triangulation(width, height, h0);
  {
    // A coarse vertex's own size is the mean length of its edges (SPEC.md section 5); psi0 is exact at each.
    const FlatMesh flat = flatten(coarse, width, height);
    const std::vector<double> size = mean_edge_length(flat);
    const std::vector<double> psi0 = psi.evaluate(flat.point);
    for (auto v = coarse.finite_vertices_begin(); v != coarse.finite_vertices_end(); ++v)
      v->info().size = size[v->info().index], v->info().psi0 = psi0[v->info().index];
  }
  FirstMesh first{coarse, rule.min_size};
  for (; first.floor < h0; first.floor *= 2.0) {
    const double floor = first.floor;
    auto size_at = [&](double psi0, double own) {
      return std::min(own, std::max(floor, rule.slope * (std::abs(psi0) - rule.margin * floor)));
    };
    for (auto v = first.triangulation.finite_vertices_begin(); v != first.triangulation.finite_vertices_end(); ++v)
      v->info().size = size_at(v->info().psi0, v->info().size);
    const SizeField field = [&](const std::vector<Vec2>& point, std::vector<double>& psi0, std::vector<double>& size) {
      psi0 = psi.evaluate(point);
      size.resize(point.size());
      for (std::size_t k = 0; k < point.size(); ++k) size[k] = size_at(psi0[k], h0);
    };
    // The splits make more vertices than the contractions leave: they stop at twice the budget. The pass cap is
    // far above what a grading takes (measured 10 to 25 passes from 64 px to 0.75 px).
    const RefineStats refined = refine_to_sizes(first.triangulation, width, height, field, 2.0 * max_vertices, 64);
    if (!refined.over_budget && vertices_asked_for(first.triangulation) <= max_vertices) return first;
    first.triangulation = coarse;
  }
  return first;  // nothing finer fits the budget: the coarse mesh
}

}  // namespace curvesmooth
