#include <curvesmooth/contours.hpp>

#include "io/json_enums.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace curvesmooth {

std::string stats_to_json(const Result& result) {
  const SmoothReport& report = result.report;
  const int width = result.mask.cols, height = result.mask.rows;
  const double pixel = width > 0 && height > 0 ? 1.0 / std::max(width, height) : 0.0;
  nlohmann::ordered_json cycles = nlohmann::ordered_json::array();
  for (const CycleStats& cycle : report.cycles) {
    cycles.push_back({{"vertices", cycle.vertices},
                      {"triangles", cycle.triangles},
                      {"min_size", cycle.min_size},
                      {"min_angle_deg", cycle.min_angle_deg},
                      {"energy", cycle.energy},
                      {"steps", cycle.steps},
                      {"pseudo_time", cycle.pseudo_time},
                      {"steady", cycle.steady},
                      {"gap", cycle.gap},
                      {"solve_seconds", cycle.solve_seconds},
                      {"remesh_seconds", cycle.remesh_seconds},
                      {"zero_plateaus", cycle.zero_plateaus}});
  }
  // NaN or infinite values (never expected) come out as null.
  const nlohmann::ordered_json document{
      {"energy", report.energy},
      {"seconds", report.seconds},
      {"lambda", report.lambda},
      {"vertices", report.vertices},
      {"vertex_budget", report.vertex_budget},
      {"stop", report.stop},
      {"width", width},
      {"height", height},
      {"pixel_size", pixel},
      {"radius_px", report.radius_px},
      {"contours", result.contours.size()},
      {"model", report.polish_px > 0 || report.data_sigma_px > 0 ? "polished" : "paper"},
      {"polish_px", report.polish_px},
      {"polish_guard_points", report.polish_guard_points},
      {"polish_seconds", report.polish_seconds},
      {"data_sigma_px", report.data_sigma_px},
      {"thin_parts", report.thin_parts},
      {"specks_cleared", report.specks_cleared},
      {"radius_auto", report.radius_auto},
      {"noise_boundary_px", report.noise_boundary_px},
      {"noise_speck_px", report.noise_speck_px},
      {"cycles", std::move(cycles)},
  };
  return document.dump(2) + "\n";
}

}  // namespace curvesmooth
