#pragma once
#include "level_set/flow.hpp"

#include <vector>

namespace curvesmooth {

/// Knobs of the primal-dual solver; the defaults are the measured best (BENCHMARKS.md, issue 2).
struct PrimalDualSettings {
  double step_ratio = 0.02;  // primal steps are multiplied by this, dual steps divided (tau * sigma fixed)
  int check_every = 10;     // iterations between two steady-state checkpoints
  // false: the checkpoints compare the TV-L1 functional, so energy() is converged too (the adaptive loop
  // compares energy() across passes); true: curve_energy() (the zero level set alone), 2 to 12 times fewer
  // iterations: what still moves then is phi's flat top inside radius 2/lambda, far from the curve.
  bool steady_on_curve = false;
};

/// Minimizes the convex lumped TV-L1 functional that the flow of SPEC.md section 2 descends,
///   sum over T of |T| |grad phi|_T + sum over i of |C_i| lambda_i |phi_i - psi0_i|
/// (per triangle T, per vertex i), with the diagonally preconditioned primal-dual method of Pock and
/// Chambolle (ICCV 2011). eps is not needed by the iteration (the dual projection handles |grad phi| = 0);
/// the reported energy is the paper's E(phi). Steps are iterations; pseudo_time stays 0 (no time step).
/// Steady when the relative change of the curve energy (or of the functional) between checkpoints
/// `check_every` iterations apart is below settings.tol on two checkpoints in a row.
/// \throw SolverError when phi becomes non-finite.
FlowResult solve_primal_dual(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                             const PrimalDualSettings& primal_dual = {});

}  // namespace curvesmooth
