#include "solve/corner_solve.hpp"
#include "solve/level_set_solver.hpp"
#include "solve/solve_cycle.hpp"

#include <cmath>

namespace curvesmooth {

LevelSetSolution solve_level_set(const std::vector<Polyline>& curves, double width, double height, double pixel,
                                 double lambda, const Options& options, const PixelMap& floor,
                                 const AdaptiveSettings& adaptive, const CornerSettings& corner_settings) {
  const SignedDistance psi(curves, std::hypot(width, height));  // the domain's diameter: see SignedDistance
  if (options.mesh == MeshMode::Adaptive)
    return solve_adaptive(psi, width, height, pixel, lambda, options, floor, adaptive, corner_settings,
                          raised_rings(curves, floor, lambda));
  LevelSetSolution solution = solve_uniform(psi, width, height, options.h > 0 ? options.h : pixel, lambda, options, floor);
  if (options.corners) solve_again_with_corners(solution, pixel, lambda, options, corner_settings);
  return solution;
}

}  // namespace curvesmooth
