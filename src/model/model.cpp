#include "model/model.hpp"

#include "model/model_settings.hpp"
#include "model/polish_solution.hpp"

namespace curvesmooth {

LevelSetSolution run_model(const std::vector<Polyline>& curves, double width, double height, double pixel, double lambda,
                           const Options& options, const PixelMap& floor, PhiReadout readout) {
  const ModelSettings& settings = model_settings();
  LevelSetSolution solution =
      solve_level_set(curves, width, height, pixel, lambda, options, floor, settings.adaptive, settings.corners);
  if (options.model == Model::Polished && options.polish_px > 0.0)
    polish_solution(solution, width, height, pixel, lambda, options, readout == PhiReadout::NearZeroSet);
  return solution;
}

}  // namespace curvesmooth
