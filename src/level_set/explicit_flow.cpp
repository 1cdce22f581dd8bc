#include "level_set/energy.hpp"
#include "level_set/flow.hpp"
#include "level_set/primal_dual_flow.hpp"
#include "level_set/steady_state.hpp"
#include "seconds_since.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace curvesmooth {

double steady_window(double lambda_max, double paper_dt) {
  const double scale = 1.0 / std::max(lambda_max, 1e-12);
  return std::max(0.5 * scale * scale, 100.0 * paper_dt);
}

FlowResult solve_explicit(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const FlatMesh& mesh = problem.mesh;
  const int n = mesh.vertex_count();
  const double eps = problem.eps, dt = settings.paper_dt;
  const double lambda_max = *std::max_element(problem.lambda.begin(), problem.lambda.end());
  double window = settings.window > 0 ? settings.window : steady_window(lambda_max, dt);
  if (settings.reinit_every > 0) {
    // Re-initialization makes E jump once per period; checkpoints a whole number of periods apart,
    // each just before a re-initialization, compare like with like.
    const double period = settings.reinit_every * dt;
    window = std::ceil(window / period - 1e-9) * period;
  }
  SteadyStateTest test(window, settings.tol);
  std::vector<double> flux(n);

  // The steady test watches a function the iteration settles: without re-initialization the lumped
  // TV-L1 functional the step descends (the paper's E is not monotone along the flow); with it the
  // curve energy, which re-initialization leaves unchanged.
  auto watched = [&] {
    return settings.reinit_every > 0 ? curve_energy(mesh, phi, problem.psi0, problem.lambda).total()
                                     : total_variation_energy(mesh, phi, problem.psi0, problem.lambda, eps);
  };
  FlowResult result;
  test.steady(0.0, watched());
  while (result.steps < settings.max_steps) {
    // Curvature flux out of each dual cell. Inside triangle T the flux out of C_i is
    // -|T| * n_T . grad(hat_i)_T (SPEC.md section 3), so one pass over the triangles fills every cell.
    std::fill(flux.begin(), flux.end(), 0.0);
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      const TriangleVertices& v = mesh.triangle[t];
      const HatGradients grad = hat_gradients(mesh, t);
      const Vec2 g = p1_gradient(v, grad, phi);
      const Vec2 normal = g / std::sqrt(dot(g, g) + eps);
      for (int k = 0; k < 3; ++k) flux[v[k]] -= mesh.area[t] * dot(normal, grad[k]);
    }
    // Forward Euler with the regularized L1 fidelity force.
    for (int i = 0; i < n; ++i) {
      const double residual = phi[i] - problem.psi0[i];
      phi[i] += dt * (flux[i] / mesh.dual_area[i] - problem.lambda[i] * residual / (std::abs(residual) + eps));
    }
    ++result.steps;
    result.pseudo_time = result.steps * dt;
    if (test.due(result.pseudo_time)) {
      const double e = watched();
      if (!std::isfinite(e)) throw SolverError("explicit scheme diverged (non-finite energy); reduce dt");
      if (test.steady(result.pseudo_time, e)) {
        result.steady = true;
        break;
      }
    }
    if (settings.reinit_every > 0 && result.steps % settings.reinit_every == 0) reinitialize(mesh, phi);
  }
  result.energy = energy(mesh, phi, problem.psi0, problem.lambda).total();
  result.seconds = seconds_since(start);
  return result;
}

FlowResult solve_flow(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                      std::vector<Vec2>* dual) {
  if (settings.scheme == Scheme::Paper) return solve_explicit(problem, phi, settings);
  return solve_primal_dual(problem, phi, settings, {}, dual);
}

}  // namespace curvesmooth
