#pragma once
#include <curvesmooth/geometry.hpp>

#include <string>
#include <vector>

namespace curvesmooth {

/// Fewer vertices, same topology: Douglas-Peucker on every ring, where a step that replaces a chain
/// of points by a straight shortcut is taken only if (1) every removed point lies within
/// `tolerance_px` of the shortcut, (2) the shortcut crosses or touches no other edge of any ring, and
/// (3) no vertex of any ring lies in the region between the chain and the shortcut. Each step thus
/// maps valid geometry to valid geometry: no self-intersection, no two rings crossing, nesting kept,
/// so hole flags, parents and orientations stay as they were. The simplified rings are within
/// `tolerance_px` of the input (Hausdorff distance). Rings keep at least 3 points; rings with fewer
/// than 4 points are returned as they are.
/// \pre contours are valid (see validity_problem); touching rings are kept apart, never merged.
/// \throw InvalidInput if tolerance_px is negative or not finite.
std::vector<Contour> simplify(const std::vector<Contour>& contours, double tolerance_px);

/// Checks that contours form valid polygon geometry: every ring has at least 3 finite points and a
/// non-zero area, no edge crosses or touches another edge (of its own ring or of another) except its
/// two neighbours at their shared end points, and every parent index is in range with holes inside
/// outer rings and outer rings inside holes (or at the top level).
/// \return an empty string when valid, else a sentence naming the first problem found.
std::string validity_problem(const std::vector<Contour>& contours);

}  // namespace curvesmooth
