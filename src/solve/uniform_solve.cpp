#include "level_set/energy.hpp"
#include "level_set/flow.hpp"
#include "level_set/zero_plateaus.hpp"
#include "solve/lambda_field.hpp"
#include "solve/solve_cycle.hpp"
#include "mesh/triangulation.hpp"
#include "seconds_since.hpp"

#include <algorithm>
#include <chrono>

namespace curvesmooth {

FlowSettings flow_settings(const Options& options) {
  FlowSettings settings;
  settings.scheme = options.scheme;
  settings.paper_dt = options.paper_dt;
  settings.reinit_every = options.reinit_every;
  settings.window = options.steady_window;
  settings.tol = options.steady_tol;
  settings.gap_tol = options.gap_tol;
  settings.max_steps = options.max_steps;
  settings.threads = options.threads;
  return settings;
}

CycleStats solve_on_mesh(const FlatMesh& mesh, const std::vector<double>& psi0, const std::vector<double>& lambda,
                         std::vector<double>& phi, const Options& options, std::vector<Vec2>* dual) {
  const FlowProblem problem{mesh, psi0, lambda, options.eps};
  const FlowSettings settings = flow_settings(options);
  FlowResult flow = solve_flow(problem, phi, settings, dual);
  // Where phi came out flat at 0 its zero set is the solver's rounding: each such plateau goes whole to one side.
  const int plateaus = decide_zero_plateaus(mesh, phi, psi0, lambda, settings.plateau_slope);
  if (plateaus > 0) flow.energy = energy(mesh, phi, psi0, lambda).total();
  CycleStats stats;
  stats.zero_plateaus = plateaus;
  stats.vertices = mesh.vertex_count();
  stats.triangles = mesh.triangle_count();
  const std::vector<double> size = mean_edge_length(mesh);
  stats.min_size = size.empty() ? 0.0 : *std::min_element(size.begin(), size.end());
  stats.min_angle_deg = min_angle_degrees(mesh);
  stats.energy = flow.energy;
  stats.steps = flow.steps;
  stats.pseudo_time = flow.pseudo_time;
  stats.steady = flow.steady;
  stats.gap = flow.gap;
  stats.solve_seconds = flow.seconds;
  if (options.on_cycle) options.on_cycle(stats);
  return stats;
}

LevelSetSolution solve_uniform(const SignedDistance& psi, double width, double height, double h, double lambda,
                               const Options& options, const PixelMap& floor) {
  const auto start = std::chrono::steady_clock::now();
  LevelSetSolution solution;
  solution.mesh = uniform_flat_mesh(width, height, h);
  solution.psi0 = psi.evaluate(solution.mesh.point);
  const double remesh = seconds_since(start);
  solution.phi = solution.psi0;
  solution.lambda_floor = floor;
  const std::vector<double> field = lambda_field(solution.mesh.point, {}, lambda, 0.0, floor);  // no corners: no pixel
  CycleStats stats = solve_on_mesh(solution.mesh, solution.psi0, field, solution.phi, options);
  stats.remesh_seconds = remesh;
  solution.report.cycles.push_back(stats);
  solution.report.stop = StopReason::UniformMesh;
  solution.report.energy = stats.energy;
  solution.report.vertices = stats.vertices;
  return solution;
}

}  // namespace curvesmooth
