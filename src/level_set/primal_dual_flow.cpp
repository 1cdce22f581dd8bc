#include "level_set/primal_dual_flow.hpp"

#include "level_set/energy.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace curvesmooth {

// The saddle-point form: min over phi, max over |y_T| <= 1 of <K phi, y> + F(phi), where
// (K phi)_T = |T| g_T (per triangle, 2 components) and F(phi) = sum_i w_i |phi_i - psi0_i|, w_i = |C_i| lambda_i.
// K^T y at vertex i is sum over T at i of |T| y_T . grad(hat_i)_T, minus the curvature flux of SPEC.md
// section 3 when y_T = n_T. Pock-Chambolle diagonal steps (alpha = 1) with a_Tk = |T| |grad(hat_k)_T|:
// sigma_T = 1 / sum_k a_Tk, tau_i = 1 / sum_{T at i} a_Tk; then ||Sigma^1/2 K Tau^1/2|| <= 1 and the
// iteration converges for any step_ratio c (tau -> c tau, sigma -> sigma / c).
FlowResult solve_primal_dual(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                             const PrimalDualSettings& primal_dual) {
  const auto start = std::chrono::steady_clock::now();
  const FlatMesh& mesh = problem.mesh;
  const int n = mesh.vertex_count(), triangles = mesh.triangle_count();
  const double c = primal_dual.step_ratio;

  // Per triangle, packed for the hot loop: vertices, the hat gradients pre-scaled by sigma_T |T| for
  // the dual step and by |T| for K^T y, and the dual variable y_T.
  struct Packed {
    int v[3];
    double sx[3], sy[3];  // sigma_T |T| grad(hat_k)_T
    double ax[3], ay[3];  // |T| grad(hat_k)_T
  };
  std::vector<Packed> packed(triangles);
  std::vector<Vec2> y(triangles);
  // Per vertex: tau_i, the shrink tau_i w_i, K^T y, and the over-relaxed phi_bar = 2 phi_new - phi_old.
  std::vector<double> tau(n, 0.0), shrink(n), kty(n), phi_bar(phi);
  for (int t = 0; t < triangles; ++t) {
    const HatGradients& grad = mesh.grad_hat[t];
    const double sigma_area = 1.0 / (c * (norm(grad[0]) + norm(grad[1]) + norm(grad[2])));
    Packed& p = packed[t];
    for (int k = 0; k < 3; ++k) {
      p.v[k] = mesh.triangle[t][k];
      p.sx[k] = sigma_area * grad[k].x, p.sy[k] = sigma_area * grad[k].y;
      p.ax[k] = mesh.area[t] * grad[k].x, p.ay[k] = mesh.area[t] * grad[k].y;
      tau[p.v[k]] += mesh.area[t] * norm(grad[k]);
    }
    // Warm start: the regularized normal of the initial phi, whose divergence is the flow's curvature.
    const Vec2 g = p1_gradient(mesh, t, phi);
    y[t] = g / std::sqrt(dot(g, g) + problem.eps);
  }
  for (int i = 0; i < n; ++i) {
    tau[i] = c / tau[i];
    shrink[i] = tau[i] * mesh.dual_area[i] * problem.lambda[i];
  }

  auto functional = [&] {
    return primal_dual.steady_on_curve ? curve_energy(mesh, phi, problem.psi0, problem.lambda).total()
                                       : total_variation_energy(mesh, phi, problem.psi0, problem.lambda, problem.eps);
  };
  FlowResult result;
  double last = functional();
  int quiet_checkpoints = 0;
  while (result.steps < settings.max_steps) {
    // Dual ascent with projection onto the unit ball, then its contribution to K^T y, in one pass.
    std::fill(kty.begin(), kty.end(), 0.0);
    for (int t = 0; t < triangles; ++t) {
      const Packed& p = packed[t];
      const double f0 = phi_bar[p.v[0]], f1 = phi_bar[p.v[1]], f2 = phi_bar[p.v[2]];
      double qx = y[t].x + f0 * p.sx[0] + f1 * p.sx[1] + f2 * p.sx[2];
      double qy = y[t].y + f0 * p.sy[0] + f1 * p.sy[1] + f2 * p.sy[2];
      const double length2 = qx * qx + qy * qy;
      if (length2 > 1.0) {
        const double inverse = 1.0 / std::sqrt(length2);
        qx *= inverse, qy *= inverse;
      }
      y[t] = {qx, qy};
      for (int k = 0; k < 3; ++k) kty[p.v[k]] += qx * p.ax[k] + qy * p.ay[k];
    }
    // Primal descent and the prox of tau_i w_i |. - psi0_i|: a shrink toward psi0.
    for (int i = 0; i < n; ++i) {
      const double old = phi[i];
      const double moved = old - tau[i] * kty[i] - problem.psi0[i];
      const double residual = moved > shrink[i] ? moved - shrink[i] : (moved < -shrink[i] ? moved + shrink[i] : 0.0);
      phi[i] = problem.psi0[i] + residual;
      phi_bar[i] = 2.0 * phi[i] - old;
    }
    ++result.steps;
    if (result.steps % primal_dual.check_every == 0) {
      const double e = functional();
      if (!std::isfinite(e)) throw SolverError("primal-dual solver produced non-finite values");
      const double change = std::abs(e - last) / std::max(std::abs(e), 1e-300);
      last = e;
      quiet_checkpoints = change < settings.tol ? quiet_checkpoints + 1 : 0;
      if (quiet_checkpoints >= 2) {
        result.steady = true;
        break;
      }
    }
  }
  result.energy = energy(mesh, phi, problem.psi0, problem.lambda).total();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace curvesmooth
