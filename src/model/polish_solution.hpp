#pragma once
#include "solve/level_set_solver.hpp"

namespace curvesmooth {

/// The default model's second stage (issues 8 and 14, Model::Polished): on the solved mesh, clears the rings no
/// TV-L1 minimizer can have, then flows the solve's curve by area-preserving curve-shortening flow for
/// t = sigma^2 / 2 (model/curve_flow.hpp; sigma from PolishSettings' reference_size and radius_cap), held off at
/// the curve's sharp turns (with options.corners: at its detected corners), and puts the flowed curve back into
/// phi as its signed distance, within max_shift of the solve's
/// (model/polish.hpp). Records sigma, the guarded points and the time in solution.report.
/// Lengths normalized; the image is [0, width] x [0, height]. With near_zero_set_only, phi's values are exact only
/// near its zero set, and elsewhere of the right sign (see phi_from_rings' reach).
void polish_solution(LevelSetSolution& solution, double width, double height, double pixel, double lambda,
                     const Options& options, bool near_zero_set_only = false);

}  // namespace curvesmooth
