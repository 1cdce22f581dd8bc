#include "corners/corner_solve.hpp"
#include "corners/corners.hpp"
#include "level_set/energy.hpp"
#include "polish_solution.hpp"
#include "level_set/transfer.hpp"
#include "level_set/zero_contour.hpp"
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
  // Start at min_size times a power of two (the largest not above h0), so that halving in the band
  // lands on min_size exactly instead of stalling within sqrt(2) of it.
  const double h0 = min_size * std::exp2(std::floor(std::log2(std::max(options.h0, min_size) / min_size)));
  Delaunay triangulation = uniform_triangulation(width, height, h0);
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
  // Corner keeping (issue 6, src/corners): the loop first runs at the constant lambda; when it stops,
  // corners are detected on its zero level set, and a second phase of max_cycles cycles runs with
  // lambda raised towards each tip and the mesh refined there. phase_start = first cycle of the phase.
  // The corner phase stops on energy or after kCornerCycles (measured: its energy settles within 0.5 %
  // by its second cycle, and the solver's own tolerance keeps it from meeting energy_rel_tol).
  constexpr int kCornerCycles = 3;
  std::vector<Corner> corners;
  bool corners_pending = options.corners;
  int phase_start = 0;
  auto start_corner_phase = [&](int cycle) {
    if (!corners_pending) return false;
    corners_pending = false;
    corners = detect_corners(zero_contour(solution.mesh, solution.phi), pixel, lambda);
    if (corners.empty()) return false;
    phase_start = cycle + 1;
    report.stop = StopReason::MaxCycles;
    return true;
  };
  auto phase_end = [&] { return phase_start + (corners.empty() ? options.max_cycles : kCornerCycles); };
  for (int cycle = 0; cycle < phase_end(); ++cycle) {
    const std::vector<double> lambda_field =
        corners.empty() ? std::vector<double>(solution.mesh.vertex_count(), lambda)
                        : corner_lambda(solution.mesh.point, corners, lambda, pixel);  // issue 6
    CycleStats stats = solve_on_mesh(solution.mesh, solution.psi0, lambda_field, solution.phi, options);
    stats.remesh_seconds = remesh_seconds;
    report.cycles.push_back(stats);
    // The energy test counts only once the band resolves the data, at a pixel or the finest size
    // allowed: two coarse meshes can give the same energy by chance (a 1024 px mask stopped at a
    // 14 px mesh that way, with a wedge across the background where one triangle spanned it).
    const bool resolved = stats.min_size <= 1.01 * std::max(pixel, min_size);
    if (cycle > phase_start && resolved) {
      const double previous = report.cycles[cycle - 1].energy;
      if (std::abs(stats.energy - previous) < options.energy_rel_tol * std::abs(previous)) {
        report.stop = StopReason::Converged;
        if (!start_corner_phase(cycle)) break;
      }
    }
    if (cycle + 1 == phase_end() && !start_corner_phase(cycle)) break;

    // SIZING and MODIFY on the current mesh.
    clock = std::chrono::steady_clock::now();
    std::vector<double> size(solution.mesh.vertex_count());
    for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
      size[v->info().index] = v->info().size;
    const std::vector<double> band_distance = distance_to_zero_set(solution.mesh, solution.phi);
    if (halve_sizes_in_band(size, band_distance, options.band_factor, min_size) <= 1.01 * min_size &&
        corners.empty() && !start_corner_phase(cycle)) {  // issue 6: the corner phase has its own cycle cap
      report.stop = StopReason::MinSize;  // the band is already at the smallest size allowed
      break;
    }
    if (!corners.empty()) halve_sizes_near_corners(solution.mesh.point, size, corners, lambda, pixel, min_size);
    limit_gradation(solution.mesh, size, options.gradation);
    for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
      v->info().size = size[v->info().index];

    // REFINE, then carry phi over by P1 interpolation and compute psi0 exactly at new vertices.
    const FlatMesh previous_mesh = std::move(solution.mesh);
    const RefineStats refined = refine_to_sizes(triangulation, width, height);
    if (refined.splits == 0 && refined.removals == 0) {
      solution.mesh = previous_mesh;
      if (cycle + 1 == phase_start || start_corner_phase(cycle)) continue;  // issue 6: solve with the corner field
      report.stop = StopReason::MinSize;  // the sizes asked for are within sqrt(2) of the mesh: nothing to do
      break;
    }
    solution.mesh = flatten(triangulation, width, height);
    solution.phi = transfer_p1(previous_mesh, solution.phi, solution.mesh.point);
    solution.psi0 = exact_psi0(triangulation, solution.mesh, psi);
    remesh_seconds = seconds_since(clock);
  }
  report.energy = report.cycles.back().energy;
  report.vertices = solution.mesh.vertex_count();
  solution.corners = std::move(corners);
  return solution;
}

LevelSetSolution solve_level_set(const std::vector<Polyline>& curves, double width, double height, double pixel,
                                 double lambda, const Options& options) {
  const SignedDistance psi(curves);
  LevelSetSolution solution;
  if (options.mesh == MeshMode::Uniform) {
    const double h = options.h > 0 ? options.h : pixel;
    solution = solve_uniform(psi, width, height, h, lambda, options);
    if (options.corners) solve_again_with_corners(solution, pixel, lambda, options);  // issue 6
  } else {
    solution = solve_adaptive(psi, width, height, pixel, lambda, options);
  }
  // Issue 8: the default model polishes the result before rasterization and contour extraction.
  if (options.model == Model::Polished && options.polish_px > 0.0)
    polish_solution(solution, width, height, pixel, lambda, options);
  return solution;
}

}  // namespace curvesmooth
