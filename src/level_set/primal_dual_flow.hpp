#pragma once
#include "level_set/flow.hpp"

#include <vector>

namespace curvesmooth {

/// Knobs of the primal-dual solver; the defaults are the measured best (BENCHMARKS.md, "Stopping rule").
struct PrimalDualSettings {
  // Vertex i's primal steps are scaled by c_i = step_scale / lambda_i, the dual steps of its triangles by the
  // inverse (Pock-Chambolle steps of phi = diag(c) u): a primal step moves phi_i by about step_scale / lambda_i,
  // a fixed fraction of the 2 / lambda_i it may travel, at every lambda and image size. Measured best of
  // 0.25 / 0.5 / 1 / 2 on four samples (BENCHMARKS.md).
  double step_scale = 0.5;
  int check_every = 10;      // iterations between two evaluations of the duality gap
  // The same while a part steps (docs/SPEC.md section 3, "Checks of the part"): a check of the part (its selection,
  // copies and sums) costs about as much as 4 or 5 of its steps, so at 20 the checks are at most a fifth of the
  // part's work. Measured on the nucleus tile, steps to the same gap rule at 10 / 15 / 20: solve 1.31 / 1.20 / 1.02 s.
  int part_check_every = 20;
  // Over-relaxation rho of both iterates (converges for 0 < rho < 2; 1 is the plain method). Measured on four
  // inputs, steps to the same gap at 1 / 1.5 / 1.8 / 1.95: 191 / 151 / 141 / 161 (2048 px scene), 131 / 101 / 91 /
  // 111 (horse), 191 / 171 / 191 / 231 (nuclei), 341 / 251 / 251 / 261 (noisy shape): 1.5 gains on all four.
  double relaxation = 1.5;
  // Half-width of the box |phi - psi0| <= box_factor * 2 / lambda_min the iterate is kept in. The continuum
  // minimizer lies inside the box with factor 1 (docs/SPEC.md section 4, "Duality gap"); 2 leaves room for
  // the discretization, and the gap is a rigorous bound for the boxed problem.
  double box_factor = 2.0;
  // The share of the gap's tolerance that elements may hold while they rest between two checks (docs/SPEC.md
  // section 3, "Steps between checks"): the gap can still fall below the tolerance with them at rest, and an element
  // whose local gap grows steps again after the next check. 0: every element steps every step.
  double resting_share = 0.1;
};

/// Minimizes the convex lumped TV-L1 functional that the flow of SPEC.md section 2 descends,
///   P(phi) = sum over T of |T| |grad phi|_T + sum over i of |C_i| lambda_i |phi_i - psi0_i|
/// (per triangle T, per vertex i), with the diagonally preconditioned primal-dual method of Pock and
/// Chambolle (ICCV 2011), over the box |phi_i - psi0_i| <= B (see PrimalDualSettings::box_factor).
/// Stops when the duality gap P(phi) - D(y), an upper bound of P(phi) - min P, is at most
/// settings.gap_tol * P(phi) (result.steady = true), or at settings.max_steps; result.gap is the last gap
/// relative to P(phi), less the rounding bound of its sums (docs/SPEC.md, "Rounding"). The reported energy is the paper's E(phi). Steps are iterations; pseudo_time stays 0.
/// \throw SolverError when phi becomes non-finite.
/// `dual`, when given, is the per-triangle dual variable y: the start when it has one entry per triangle (a warm
/// start carried from a previous mesh), else the regularized normal of phi; the final y on return.
FlowResult solve_primal_dual(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                             const PrimalDualSettings& primal_dual = {}, std::vector<Vec2>* dual = nullptr);

/// The duality gap of the boxed lumped TV-L1 problem at the pair (phi, y), relative to P(phi):
/// (P(phi) - D(y)) / P(phi) with D(y) = sum_i [q_i psi0_i - B max(0, |q_i| - |C_i| lambda_i)], q = K^T y,
/// (K^T y)_i = sum over T at i of |T| y_T . grad(hat_i)_T. y is per triangle with |y_T| <= 1.
/// Exposed for tests: it is >= 0 for every feasible pair and 0 only at a saddle point.
double relative_duality_gap(const FlowProblem& problem, const std::vector<double>& phi, const std::vector<Vec2>& y,
                            double box);

}  // namespace curvesmooth
