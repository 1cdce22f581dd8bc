#include "level_set_solver.hpp"

#include <curvesmooth/errors.hpp>

namespace curvesmooth {

LevelSetSolution solve_uniform(const SignedDistance& psi, double width, double height, double h, double lambda,
                               const Options& options);

LevelSetSolution solve_level_set(const std::vector<Polyline>& curves, double width, double height, double pixel,
                                 double lambda, const Options& options) {
  const SignedDistance psi(curves);
  if (options.mesh == MeshMode::Uniform) {
    const double h = options.h > 0 ? options.h : pixel;
    return solve_uniform(psi, width, height, h, lambda, options);
  }
  throw InvalidInput("adaptive mesh mode is not built yet; use the uniform mesh");
}

}  // namespace curvesmooth
