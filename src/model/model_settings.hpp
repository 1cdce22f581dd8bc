#pragma once
// Every tuning constant of the default model (issue 14, item 2), with its meaning and unit: the table that
// docs/SPEC.md ("The model's constants") points to. The stages that model must not include (front, corners,
// geometry, solve) define their own groups next to their code and are handed them; the rest are here.
// Public options (include/curvesmooth/options.hpp) are not repeated.
#include "corners/corners.hpp"
#include "front/noise_scale.hpp"
#include "front/thin_parts.hpp"
#include "geometry/subcritical_rings.hpp"
#include "solve/adaptive_settings.hpp"

namespace curvesmooth {

/// `--radius auto` (model/auto_radius.hpp).
struct AutoRadiusSettings {
  double data_sigma_px = 1.0;  // the mask is read at this blur (px), the scale the estimate was measured at
  NoiseScaleSettings noise;    // front/noise_scale.hpp
};

/// The polish after the solve (model/polish.hpp, model/polish_solution.cpp; issue 8), chosen by
/// tools/bench_accuracy and the corner tests (BENCHMARKS.md, issues 6 and 8).
struct PolishSettings {
  double reference_size = 512.0;     // px: sigma = Options::polish_px up to this longer side, the same fraction of
                                     // the image above (the noise does not grow with the image, the shapes do)
  double radius_cap = 1.5;           // sigma is at most this many radii R = 2 / lambda: what R keeps, the polish keeps
  double kept_width_px = 1.0;        // px: a strip R wide (the thinnest TV-L1 keeps) keeps this much after the polish
                                     // moved both sides by max_shift: sigma <= (R - this) / (2 max_shift). At R 2 px
                                     // sigma 3 px cut tentacle tips into 20 to 40 px pieces; binds below R 3.4 px
  int steps = 4;                     // implicit Euler steps of t / steps: (1 + t k^2 / n)^-n is within a few % of
                                     // the Gaussian's exp(-t k^2) on the wiggles that matter, for n solves
  double guard_radius = 2.0;         // sigma units: the diffusivity rises from 0 at a sharp turn to 1 this far off
  double corner_guard_radius = 3.0;  // sigma units: the same from a detected corner's peak, with corner keeping
  double truncate = 0.5;             // sigma units: the signed distance is cut to +-this first (not with corners),
                                     // so thin parts do not thin
  double max_shift = 0.3;            // sigma units: the zero set moves at most this far (and the output's
                                     // sub-critical rule allows a critical disk to have shrunk by it)
  double cg_tolerance = 1e-7;        // relative residual of each heat step's CG (errors ~1e-7 of the image size)
  int cg_min_iterations = 500;       // CG runs up to max(this, vertices) iterations, then sparse Cholesky
};

/// Giving each ring its area back after the polish (model/keep_ring_areas.hpp).
struct RingAreaSettings {
  int match_samples = 64;         // at most this many evenly spaced points of a ring vote for its match ...
  double match_share = 0.5;       // ... and the match needs at least this share of them (dimensionless)
  double side_tolerance = 1e-12;  // a segment within this fraction of the image size of a side lies on it
};

/// The sub-critical rule (geometry/subcritical_rings.hpp) in the model and output stages.
struct SubcriticalSettings {
  SubcriticalRule rule;         // the area bound and its border test (geometry/subcritical_rings.hpp)
  double cleared_phi = 1e-12;   // normalized: a cleared vertex gets |phi| at least this, so its new sign holds
  double floor_px = 1.0;        // px: the output's drop radius is never below min(this, R), whatever the
                                // polish's shift (a star's tip left a 1 px island at 1024 px, --corners)
};

/// The label path (labels/smooth_crop.cpp).
struct LabelSettings {
  double crop_start_size = 0.25;  // a crop's first mesh size is at most this fraction of its longer side
};

/// All of it, in the order the data flows.
struct ModelSettings {
  AutoRadiusSettings auto_radius;   // --radius auto: R read from the mask
  ThinPartSettings thin;            // thin parts kept by a lambda floor (front/thin_parts.hpp)
  AdaptiveSettings adaptive;        // the adaptive loop (solve/adaptive_settings.hpp)
  CornerSettings corners;           // corner keeping and the polish's sharp turns (corners/corners.hpp)
  PolishSettings polish;            // the heat-flow polish
  RingAreaSettings ring_areas;      // the polish's shrinkage undone
  SubcriticalSettings subcritical;  // rings no minimizer can have, cleared and dropped
  LabelSettings labels;             // the label path's crops
};

/// The settings the library runs with: the defaults above.
inline const ModelSettings& model_settings() {
  static const ModelSettings settings;
  return settings;
}

}  // namespace curvesmooth
