#pragma once
#include "solve/level_set_solver.hpp"

namespace curvesmooth {

/// Corner keeping on a fixed mesh (issue 6, the uniform mode): detects corners on the zero level set
/// of `solution` (solved at the constant `lambda`), and when there are any, solves again on the same
/// mesh from the current phi with the corner lambda field; the second solve's stats are appended.
void solve_again_with_corners(LevelSetSolution& solution, double pixel, double lambda, const Options& options,
                              const CornerSettings& corner_settings = {});

}  // namespace curvesmooth
