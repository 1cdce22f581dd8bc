#pragma once
#include "level_set/flow.hpp"
#include "solve/level_set_solver.hpp"
#include "solve/raised_rings.hpp"

namespace curvesmooth {

/// The solver settings the options ask for.
FlowSettings flow_settings(const Options& options);

/// SOLVE on one mesh: evolves phi to a steady state and fills the cycle's statistics
/// (remesh_seconds is left for the caller).
/// `dual` carries the primal-dual solver's dual variable between solves (see solve_flow).
CycleStats solve_on_mesh(const FlatMesh& mesh, const std::vector<double>& psi0, const std::vector<double>& lambda,
                         std::vector<double>& phi, const Options& options, std::vector<Vec2>* dual = nullptr);

/// The paper's "uniform" mode: one solve on a near-uniform mesh of size h.
LevelSetSolution solve_uniform(const SignedDistance& psi, double width, double height, double h, double lambda,
                               const Options& options, const PixelMap& floor = {});

/// The adaptive loop SOLVE -> SIZING -> MODIFY -> REFINE (SPEC.md section 5). `raised`: the data's rings on which
/// `floor` raises lambda (the finer finest size follows them); by default all of the domain counts as raised.
LevelSetSolution solve_adaptive(const SignedDistance& psi, double width, double height, double pixel, double lambda,
                                const Options& options, const PixelMap& floor = {},
                                const AdaptiveSettings& settings = {}, const CornerSettings& corner_settings = {},
                                const RaisedRings& raised = {});

}  // namespace curvesmooth
