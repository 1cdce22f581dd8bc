#include "level_set/primal_dual_flow.hpp"

#include "level_set/energy.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace curvesmooth {

namespace {

// The box half-width B: box_factor times the continuum bound 2 / lambda_min on |phi* - psi0|.
double box_half_width(const std::vector<double>& lambda, double box_factor) {
  const double lambda_min = *std::min_element(lambda.begin(), lambda.end());
  return box_factor * 2.0 / lambda_min;
}

// P(phi) and D(y) of the boxed problem (see relative_duality_gap), given q = K^T y.
struct GapTerms {
  double primal = 0.0, dual = 0.0;
};

GapTerms gap_terms(const FlowProblem& problem, const std::vector<double>& phi, const std::vector<double>& q,
                   double box) {
  const FlatMesh& mesh = problem.mesh;
  GapTerms terms;
  for (int t = 0; t < mesh.triangle_count(); ++t) terms.primal += mesh.area[t] * norm(p1_gradient(mesh, t, phi));
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const double w = mesh.dual_area[i] * problem.lambda[i];
    terms.primal += w * std::abs(phi[i] - problem.psi0[i]);
    // min over |d| <= B of q (psi0 + d) + w |d|: at d = 0 when |q| <= w, else at the box's end.
    terms.dual += q[i] * problem.psi0[i] - box * std::max(0.0, std::abs(q[i]) - w);
  }
  return terms;
}

}  // namespace

double relative_duality_gap(const FlowProblem& problem, const std::vector<double>& phi, const std::vector<Vec2>& y,
                            double box) {
  const FlatMesh& mesh = problem.mesh;
  std::vector<double> q(mesh.vertex_count(), 0.0);
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) q[mesh.triangle[t][k]] += mesh.area[t] * dot(y[t], mesh.grad_hat[t][k]);
  const GapTerms terms = gap_terms(problem, phi, q, box);
  return (terms.primal - terms.dual) / std::max(terms.primal, 1e-300);
}

// The saddle-point form: min over phi in the box, max over |y_T| <= 1 of <K phi, y> + F(phi), where
// (K phi)_T = |T| g_T (per triangle, 2 components) and F(phi) = sum_i w_i |phi_i - psi0_i|, w_i = |C_i| lambda_i.
// K^T y at vertex i is sum over T at i of |T| y_T . grad(hat_i)_T, minus the curvature flux of SPEC.md
// section 3 when y_T = n_T. Pock-Chambolle diagonal steps (alpha = 1) with a_Tk = |T| |grad(hat_k)_T|:
// sigma_T = 1 / sum_k a_Tk, tau_i = 1 / sum_{T at i} a_Tk; then ||Sigma^1/2 K Tau^1/2|| <= 1 and the
// iteration converges for any c > 0 (tau -> c tau, sigma -> sigma / c). K^T y is O(|T| |grad hat|), so a primal
// step moves phi by about c (normalized length): c = step_scale / lambda_max matches the step to the distance
// phi must travel, at most 2 / lambda (docs/SPEC.md, "Duality gap").
FlowResult solve_primal_dual(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                             const PrimalDualSettings& primal_dual, std::vector<Vec2>* dual) {
  const auto start = std::chrono::steady_clock::now();
  const FlatMesh& mesh = problem.mesh;
  const int n = mesh.vertex_count(), triangles = mesh.triangle_count();
  const double c = primal_dual.step_scale / *std::max_element(problem.lambda.begin(), problem.lambda.end());
  const double box = box_half_width(problem.lambda, primal_dual.box_factor);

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
  std::vector<double> tau(n, 0.0), shrink(n), kty(n), phi_bar(n);
  for (int i = 0; i < n; ++i) phi[i] = std::clamp(phi[i], problem.psi0[i] - box, problem.psi0[i] + box);
  phi_bar = phi;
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
    // Warm start: the given dual, else the regularized normal of the initial phi, whose divergence is the
    // flow's curvature.
    if (dual && static_cast<int>(dual->size()) == triangles) {
      y[t] = (*dual)[t];
    } else {
      const Vec2 g = p1_gradient(mesh, t, phi);
      y[t] = g / std::sqrt(dot(g, g) + problem.eps);
    }
  }
  for (int i = 0; i < n; ++i) {
    tau[i] = c / tau[i];
    shrink[i] = tau[i] * mesh.dual_area[i] * problem.lambda[i];
  }

  FlowResult result;
  result.gap = 1.0;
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
    // The duality gap of the pair (phi, y) before the primal step: kty is K^T y of this y.
    if (result.steps % primal_dual.check_every == 0) {
      const GapTerms terms = gap_terms(problem, phi, kty, box);
      if (!std::isfinite(terms.primal)) throw SolverError("primal-dual solver produced non-finite values");
      result.gap = (terms.primal - terms.dual) / std::max(terms.primal, 1e-300);
      if (result.gap <= settings.gap_tol) {
        result.steady = true;
        break;
      }
    }
    // Primal descent and the prox of tau_i w_i |. - psi0_i| on the box: a shrink toward psi0, then a clamp.
    for (int i = 0; i < n; ++i) {
      const double old = phi[i];
      const double moved = old - tau[i] * kty[i] - problem.psi0[i];
      const double residual = moved > shrink[i] ? moved - shrink[i] : (moved < -shrink[i] ? moved + shrink[i] : 0.0);
      phi[i] = problem.psi0[i] + std::clamp(residual, -box, box);
      phi_bar[i] = 2.0 * phi[i] - old;
    }
    ++result.steps;
  }
  if (dual) *dual = std::move(y);
  result.energy = energy(mesh, phi, problem.psi0, problem.lambda).total();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace curvesmooth
