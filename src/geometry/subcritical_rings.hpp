#pragma once
#include <curvesmooth/geometry.hpp>

#include "geometry/polyline.hpp"

#include <opencv2/core.hpp>

#include <functional>
#include <vector>

namespace curvesmooth {

/// The rule's two constants. Held by ModelSettings (model/model_settings.hpp), which hands it here.
struct SubcriticalRule {
  double border_share = 0.25;       // a ring on the border goes below this share of the critical disk's area
                                    // (the quarter disk of drop_subcritical_rings' proof; a bound, not a knob)
  double border_tolerance = 1e-9;   // a point within this fraction of the image size of a side is on the border
};

/// Whether a closed ring is below the critical area: |area| < pi r_c^2, or, when the ring touches the border of
/// [0, width] x [0, height], below min(rule.border_share of it, r_c h / 2) with h the shorter side, and at most
/// half the rectangle (see drop_subcritical_rings for why).
bool is_subcritical(const Polyline& ring, double width, double height, double critical_radius,
                    const SubcriticalRule& rule = {});

/// Removes the components and holes that no minimizer of Per(S) + lambda |S symdiff S0| can have,
/// and clears them from the mask. Keeping a component C pays its perimeter and gains at most
/// lambda |C|; by the isoperimetric inequality Per(C) >= 2 sqrt(pi |C|), so C can only pay off
/// when |C| > pi (2 / lambda)^2, the critical disk (SPEC.md section 2); the same holds for a hole
/// (the complement's component). A ring touching the image border has its perimeter partly on the
/// border, where it costs nothing; the quarter disk bound, pi (2 / lambda)^2 / 4, covers it while the ring is
/// smaller than a strip across the image (perimeter h: the bound (2 / lambda) h / 2) and than half of it.
/// What the discrete solution can leave below these areas (sub-pixel remnants of a blob that sat
/// at the critical scale) is an artefact, not an answer.
/// \param critical_radius_px per ring (pixel coordinates): 2 / (lambda * pixel size) in pixels, with
/// the largest lambda the ring sits in.
/// Descendants of a removed ring go with it; parents are renumbered.
void drop_subcritical_rings(std::vector<Contour>& contours, cv::Mat& mask,
                            const std::function<double(const Ring&)>& critical_radius_px,
                            const SubcriticalRule& rule = {});

/// The same with one critical radius (pixels) for every ring.
void drop_subcritical_rings(std::vector<Contour>& contours, cv::Mat& mask, double critical_radius_px,
                            const SubcriticalRule& rule = {});

}  // namespace curvesmooth
