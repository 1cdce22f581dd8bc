#pragma once
// The adaptive loop's constants (SPEC.md section 5). Held by ModelSettings (model/model_settings.hpp), which the
// model hands to solve_level_set; defined here because solve must not include model.

namespace curvesmooth {

/// Tuning of the adaptive loop (solve/solve_cycle.hpp, solve_adaptive), beyond the public Options.
struct AdaptiveSettings {
  double automatic_min_size_px = 1.0;       // Options::min_size_px = 0 (automatic): the finest size asked for, and
                                            // under the polish at least ...
  double automatic_min_size_radius = 0.125; // ... this many radii (R / 8 from R = 8 px: a quarter of the smallest
                                            // arcs' radius, R / 2; docs/SPEC.md section 5, "Smallest size")
  double min_size_radius = 0.5;   // the finest mesh size is at most this many radii R = 2 / lambda when the polish
                                  // redraws the curve and lambda is raised nowhere (R / 2 against R / 4: the
                                  // default's accuracy tables the same within 0.01 px; BENCHMARKS.md, "Speed and
                                  // memory, session 16"; docs/SPEC.md section 5), ...
  double raised_min_size_radius = 0.25;  // ... else at most this many: the paper model, whose curve is the output
                                         // (R / 2 moved its p95 by 0.3 px and doubled its wrong components), corner
                                         // keeping, and the rings thin parts raise lambda on (R / 2 on their rings
                                         // outside the parts: thin-part p95s up 0.01 to 0.04 px, the comb's above
                                         // potrace's; docs/SPEC.md section 5, "Smallest size") ...
  double min_size_pixel = 0.25;   // ... which needs no finer than this many pixels (the output is read at pixel
                                  // centres; R 0.5 px made 1/8 px meshes, 73000 vertices on 32 x 32 px), ...
  double min_size_side = 0.25;    // ... and this fraction of the shorter side (a band 1 px high needs < 1 px)
  double size_slack = 1.01;       // a band within this factor of a size counts as at it (dimensionless)
  double grading_margin = 0.5;    // the first mesh's finest band reaches this many min_size beyond band_factor
                                  // min_size, where the first solve's boundary lies (0: 5 cycles instead of 1 at
                                  // 2048 px; 0.5 and 1 the same tables, 0.5 with 8 % fewer vertices; BENCHMARKS.md)
  double budget_base = 100000.0;  // vertices added to both terms of the automatic vertex budget (the coarse mesh)
  double budget_per_band = 24.0;  // boundary term: this times band_factor vertices per min_size of boundary
                                  // (48 at band_factor 2: 2.7 times the most measured at 3, BENCHMARKS.md "Vertex
                                  // budget"; the same budget as 16 at the band factor 3 it had before issue 15)
  int corner_cycles = 3;          // most cycles of the corner phase (its energy settles within 0.5 % by the 2nd)
};

}  // namespace curvesmooth
