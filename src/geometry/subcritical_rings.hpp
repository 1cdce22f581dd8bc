#pragma once
#include <curvesmooth/geometry.hpp>

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// Removes the components and holes that no minimizer of Per(S) + lambda |S symdiff S0| can have,
/// and clears them from the mask. Keeping a component C pays its perimeter and gains at most
/// lambda |C|; by the isoperimetric inequality Per(C) >= 2 sqrt(pi |C|), so C can only pay off
/// when |C| > pi (2 / lambda)^2, the critical disk (SPEC.md section 2); the same holds for a hole
/// (the complement's component). A ring touching the image border has its perimeter partly on the
/// border, where it costs nothing; the quarter disk bound, pi (2 / lambda)^2 / 4, covers it.
/// What the discrete solution can leave below these areas (sub-pixel remnants of a blob that sat
/// at the critical scale) is an artefact, not an answer.
/// \param critical_radius_px 2 / (lambda * pixel size): the critical radius in pixels.
/// Descendants of a removed ring go with it; parents are renumbered.
void drop_subcritical_rings(std::vector<Contour>& contours, cv::Mat& mask, double critical_radius_px);

}  // namespace curvesmooth
