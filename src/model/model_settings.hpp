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

/// The polish after the solve (model/polish_solution.cpp, model/curve_flow.hpp, model/polish.hpp; issues 8 and
/// 14), chosen by tools/bench_accuracy and the corner tests (BENCHMARKS.md, issues 6, 8 and 14).
struct PolishSettings {
  double reference_size = 512.0;     // px: sigma = Options::polish_px up to this longer side, the same fraction of
                                     // the image above (the noise does not grow with the image, the shapes do)
  double radius_cap = 1.5;           // sigma is at most this many radii R = 2 / lambda: what R keeps, the polish keeps
  int steps = 16;                    // semi-implicit steps of the curve flow over t = sigma^2 / 2 (a ring's wiggle of
                                     // wavenumber k is damped by (1 + t k^2 / n)^-n, within 3 % of exp(-t k^2)
                                     // where that is above 0.05)
  double guard_radius = 2.0;         // sigma units: the speed rises from 0 at a sharp turn to 1 this far off
  double corner_guard_radius = 3.0;  // sigma units: the same from a detected corner's peak, with corner keeping
  double exact_reach_px = 2.0;       // px beyond max_shift: phi_from_rings' first reach when only the zero set is
                                     // read (a speed knob: the values read are exact at any reach)
  double max_shift = 0.3;            // sigma units: the zero set ends at most this far from the solve's (and the
                                     // output's sub-critical rule allows a critical disk to have shrunk by it)
  double merge_length_px = 0.01;     // px: curve points nearer than this are merged (the flow crowds points at a
                                     // retreating tip, where they would cross at rounding's scale)
  double side_tolerance = 1e-12;     // a point within this fraction of the image size of a side lies on it
  double lifetime_share = 0.5;       // a ring of area A flows for at most this share of A / 2 pi, the time the
                                     // flow would take to make it vanish (model/curve_flow.hpp)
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
  PolishSettings polish;            // the curve-flow polish
  SubcriticalSettings subcritical;  // rings no minimizer can have, cleared and dropped
  LabelSettings labels;             // the label path's crops
};

/// The settings the library runs with: the defaults above.
inline const ModelSettings& model_settings() {
  static const ModelSettings settings;
  return settings;
}

}  // namespace curvesmooth
