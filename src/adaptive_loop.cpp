#include "level_set/energy.hpp"
#include "level_set/transfer.hpp"
#include "mesh/refine.hpp"
#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"
#include "solve_cycle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace curvesmooth {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// psi0 per vertex in flat order: the value each vertex carries, computed exactly (never
// interpolated, SPEC.md section 4) for the vertices that do not have one yet.
std::vector<double> exact_psi0(Delaunay& triangulation, const FlatMesh& mesh, const SignedDistance& psi) {
  std::vector<Delaunay::Vertex_handle> vertex(mesh.vertex_count());
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
    vertex[v->info().index] = v;
  std::vector<int> missing;
  for (int i = 0; i < mesh.vertex_count(); ++i)
    if (std::isnan(vertex[i]->info().psi0)) missing.push_back(i);
  const long count = static_cast<long>(missing.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) vertex[missing[k]]->info().psi0 = psi(mesh.point[missing[k]]);
  std::vector<double> psi0(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) psi0[i] = vertex[i]->info().psi0;
  return psi0;
}

}  // namespace

LevelSetSolution solve_adaptive(const SignedDistance& psi, double width, double height, double pixel, double lambda,
                                const Options& options) {
  auto clock = std::chrono::steady_clock::now();
  const double min_size = options.min_size_px * pixel;
  Delaunay triangulation = uniform_triangulation(width, height, std::max(options.h0, min_size));
  LevelSetSolution solution;
  solution.mesh = flatten(triangulation, width, height);
  {
    // Each vertex carries a size: initially the mean length of its edges (SPEC.md section 5).
    const std::vector<double> size = mean_edge_length(solution.mesh);
    for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
      v->info().size = size[v->info().index];
  }
  solution.psi0 = exact_psi0(triangulation, solution.mesh, psi);
  solution.phi = solution.psi0;
  double remesh_seconds = seconds_since(clock);

  SmoothReport& report = solution.report;
  report.stop = StopReason::MaxCycles;
  for (int cycle = 0; cycle < options.max_cycles; ++cycle) {
    const std::vector<double> lambda_field(solution.mesh.vertex_count(), lambda);
    CycleStats stats = solve_on_mesh(solution.mesh, solution.psi0, lambda_field, solution.phi, options);
    stats.remesh_seconds = remesh_seconds;
    report.cycles.push_back(stats);
    if (cycle > 0) {
      const double previous = report.cycles[cycle - 1].energy;
      if (std::abs(stats.energy - previous) < options.energy_rel_tol * std::abs(previous)) {
        report.stop = StopReason::Converged;
        break;
      }
    }
    if (cycle + 1 == options.max_cycles) break;

    // SIZING and MODIFY on the current mesh.
    clock = std::chrono::steady_clock::now();
    std::vector<double> size(solution.mesh.vertex_count());
    for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
      size[v->info().index] = v->info().size;
    if (halve_sizes_in_band(size, solution.phi, options.band_factor, min_size) <= 1.01 * min_size) {
      report.stop = StopReason::MinSize;  // the band is already at the smallest size allowed
      break;
    }
    limit_gradation(solution.mesh, size, options.gradation);
    for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
      v->info().size = size[v->info().index];

    // REFINE, then carry phi over by P1 interpolation and compute psi0 exactly at new vertices.
    const FlatMesh previous_mesh = std::move(solution.mesh);
    const RefineStats refined = refine_to_sizes(triangulation, width, height);
    if (refined.splits == 0 && refined.removals == 0) {
      report.stop = StopReason::MinSize;  // the sizes asked for are within sqrt(2) of the mesh: nothing to do
      solution.mesh = previous_mesh;
      break;
    }
    solution.mesh = flatten(triangulation, width, height);
    solution.phi = transfer_p1(previous_mesh, solution.phi, solution.mesh.point);
    solution.psi0 = exact_psi0(triangulation, solution.mesh, psi);
    remesh_seconds = seconds_since(clock);
  }
  report.energy = report.cycles.back().energy;
  report.vertices = solution.mesh.vertex_count();
  return solution;
}

LevelSetSolution solve_level_set(const std::vector<Polyline>& curves, double width, double height, double pixel,
                                 double lambda, const Options& options) {
  const SignedDistance psi(curves);
  if (options.mesh == MeshMode::Uniform) {
    const double h = options.h > 0 ? options.h : pixel;
    return solve_uniform(psi, width, height, h, lambda, options);
  }
  return solve_adaptive(psi, width, height, pixel, lambda, options);
}

}  // namespace curvesmooth
