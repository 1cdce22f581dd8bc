#include "output/finished_result.hpp"

#include "corners/corners.hpp"
#include "critical_radius.hpp"
#include "geometry/rings.hpp"
#include "geometry/subcritical_rings.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangle_locator.hpp"
#include "model/model_settings.hpp"
#include "render/diagonal_contacts.hpp"
#include "render/rasterize_mesh.hpp"
#include "render/raster_only_holes.hpp"
#include "solve/lambda_field.hpp"

#include <algorithm>
#include <optional>

namespace curvesmooth {

Result finished_result(const LevelSetSolution& solution, int width, int height, double pixel, double lambda) {
  Result result;
  result.mask = rasterize_phi(solution.mesh, solution.phi, width, height, pixel);
  result.contours = nest_rings(zero_contour(solution.mesh, solution.phi), 1.0 / pixel);
  // The largest lambda a ring sits in sets the smallest area a minimizer may give it: the base lambda,
  // or with corner keeping the field near a tip. The polish (issue 8) then moved the curve by at most its
  // max shift, so a critical disk may have shrunk by that much. Below that, a floor of one pixel (or the
  // base radius when it is smaller): near a kept corner the two terms leave nothing, and a star's tip,
  // pinched by the polish, left a one-pixel island there (1024 px, --corners).
  const ModelSettings& settings = model_settings();
  const double polish_shift_px = settings.polish.max_shift * solution.report.polish_px;
  const double floor_px = std::min(settings.subcritical.floor_px, critical_radius_px(lambda, pixel));
  // The one radius rule, for the lambda that holds at a ring or a pixel.
  auto dropped_below_px = [&](double local_lambda) {
    return std::max(floor_px, critical_radius_px(local_lambda, pixel) - polish_shift_px);
  };
  drop_subcritical_rings(
      result.contours, result.mask,
      [&](const Ring& ring_px) {
        return dropped_below_px(largest_ring_lambda(to_polyline(ring_px, pixel), solution.corners, lambda, pixel,
                                                    solution.lambda_floor, settings.corners));
      },
      settings.subcritical.rule);
  // Holes of the raster that the contours do not have (a sub-pixel channel between pixel centres), by the same
  // radius rule at their first pixel.
  fill_raster_only_holes(result.mask, result.contours, [&](double x, double y) {
    const double floor = solution.lambda_floor.empty() ? 0.0 : solution.lambda_floor.at(x * pixel, y * pixel);
    return dropped_below_px(std::max(lambda, floor));
  });
  // After the drop, which may leave or make new corner contacts. The locator is built only if one is found.
  std::optional<TriangleLocator> locator;
  clear_diagonal_contacts(result.mask, [&](double x, double y) {
    if (!locator) locator.emplace(solution.mesh);
    return locator->interpolate({x * pixel, y * pixel}, solution.phi);
  });
  return result;
}

}  // namespace curvesmooth
