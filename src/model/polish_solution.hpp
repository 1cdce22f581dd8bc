#pragma once
#include "solve/level_set_solver.hpp"

namespace curvesmooth {

/// The default model's second stage (issue 8, Model::Polished): on the solved mesh, clears the rings no
/// TV-L1 minimizer can have, then runs the heat-flow polish (model/polish.hpp) at the sigma of
/// PolishSettings' reference_size and radius_cap (model/model_settings.hpp), held off at the curve's sharp
/// turns (with options.corners: at its detected corners), gives each ring back its area
/// (model/keep_ring_areas.hpp), and records sigma, the guarded points and the time in solution.report.
/// Lengths normalized; the image is [0, width] x [0, height].
void polish_solution(LevelSetSolution& solution, double width, double height, double pixel, double lambda,
                     const Options& options);

}  // namespace curvesmooth
