#include "model/polish_solution.hpp"

#include "corners/corners.hpp"
#include "model/clear_subcritical.hpp"
#include "model/curve_flow.hpp"
#include "model/model_settings.hpp"
#include "model/polish.hpp"
#include "level_set/zero_contour.hpp"
#include "seconds_since.hpp"
#include "solve/lambda_field.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace curvesmooth {

void polish_solution(LevelSetSolution& solution, double width, double height, double pixel, double lambda,
                     const Options& options, bool near_zero_set_only) {
  const auto clock = std::chrono::steady_clock::now();
  const ModelSettings& settings = model_settings();
  const PolishSettings& polish = settings.polish;
  // polish_px pixels up to 512 px images, then the same fraction of the image: shapes grow with the image and the
  // pixel noise does not, so a larger image affords more smoothing for the same shrinkage t kappa (measured at
  // 1024 px, BENCHMARKS.md). Never more than radius_cap times the model's own scale R = 2 / lambda. No cap for
  // thin strips: the flow keeps every curve embedded and, its area given back, moves a strip's sides out
  // (docs/SPEC.md, "The polish").
  const double sigma = std::max(
      0.0, std::min(options.polish_px * std::max(pixel, 1.0 / polish.reference_size), polish.radius_cap * 2.0 / lambda));
  std::vector<Polyline> rings = zero_contour(solution.mesh, solution.phi);
  const int cleared =
      clear_subcritical_regions(solution.mesh, rings, solution.phi, width, height, [&](const Polyline& ring) {
        const double largest =
            largest_ring_lambda(ring, solution.corners, lambda, pixel, solution.lambda_floor, settings.corners);
        return 2.0 / largest;
      });
  if (cleared > 0) rings = zero_contour(solution.mesh, solution.phi);
  // Where the polish holds off. With corner keeping, at the corners the corner field made sharp (the
  // rest of the curve is smoothed fully); without, at every sharp turn, short features included.
  std::vector<Vec2> guarded;
  if (options.corners)
    for (const Corner& corner : detect_corners(rings, pixel, lambda, settings.corners)) guarded.push_back(corner.peak);
  else
    guarded = sharp_turn_points(rings, pixel, lambda, settings.corners);
  const double guard_radius = (options.corners ? polish.corner_guard_radius : polish.guard_radius) * sigma;
  std::vector<Vec2> points;
  for (const Polyline& ring : rings) points.insert(points.end(), ring.begin(), ring.end());
  const std::vector<double> weight = distance_guard(points, guarded, guard_radius);
  const double side_tolerance = polish.side_tolerance * std::max(width, height);
  if (sigma > 0.0) {
    const std::vector<Polyline> flowed = curve_shortening_flow(rings, weight, 0.5 * sigma * sigma, polish.steps, width,
                                                               height, side_tolerance, polish.merge_length_px * pixel,
                                                               polish.lifetime_share);
    // The reach: the shift, and a few pixels more, where the triangles the new zero set crosses lie (it doubles
    // when one of them reaches further).
    const double max_shift = polish.max_shift * sigma;
    const double reach =
        near_zero_set_only ? max_shift + polish.exact_reach_px * pixel : std::numeric_limits<double>::infinity();
    phi_from_rings(solution.mesh, solution.phi, flowed, max_shift, width, height, side_tolerance, reach);
  }
  solution.report.polish_px = sigma / pixel;
  solution.report.polish_guard_points = static_cast<int>(guarded.size());
  solution.report.polish_seconds = seconds_since(clock);
}

}  // namespace curvesmooth
