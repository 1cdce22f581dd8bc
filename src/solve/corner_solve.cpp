#include "solve/corner_solve.hpp"

#include "corners/corners.hpp"
#include "level_set/zero_contour.hpp"
#include "solve/lambda_field.hpp"
#include "solve/solve_cycle.hpp"

namespace curvesmooth {

void solve_again_with_corners(LevelSetSolution& solution, double pixel, double lambda, const Options& options,
                              const CornerSettings& corner_settings) {
  const std::vector<Corner> corners =
      detect_corners(zero_contour(solution.mesh, solution.phi), pixel, lambda, corner_settings);
  if (corners.empty()) return;
  solution.corners = corners;
  const std::vector<double> field =
      lambda_field(solution.mesh.point, corners, lambda, pixel, solution.lambda_floor, corner_settings);
  const CycleStats stats = solve_on_mesh(solution.mesh, solution.psi0, field, solution.phi, options);
  solution.report.cycles.push_back(stats);
  solution.report.energy = stats.energy;
}

}  // namespace curvesmooth
