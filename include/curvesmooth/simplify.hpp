#pragma once
#include <curvesmooth/geometry.hpp>
#include <curvesmooth/labels.hpp>

#include <string>
#include <vector>

namespace curvesmooth {

/// Fewer vertices, same topology: CGAL's Polyline_simplification_2 on one constrained triangulation of all
/// the rings. A vertex is removed only while every original vertex it stood for lies within `tolerance_px`
/// of the new edge (so the result is within `tolerance_px` of the input, Hausdorff) and no edge of any ring
/// is crossed: no self-intersection, no two rings crossing, nesting kept, so hole flags, parents and
/// orientations stay as they were. Rings keep at least 3 points; rings with fewer than 4 points are
/// returned as they are.
/// \pre contours are valid (see validity_problem); touching rings are kept apart, never merged.
/// \throw InvalidInput if tolerance_px is negative or not finite.
std::vector<Contour> simplify(const std::vector<Contour>& contours, double tolerance_px);

/// The partition's contours simplified as one set (as above): an edge two labels share is simplified once,
/// so it stays shared, the same points on both sides. The label image is not changed.
/// \throw InvalidInput if tolerance_px is negative or not finite.
LabelResult simplify(const LabelResult& result, double tolerance_px);

/// Checks that contours form valid polygon geometry: every ring has at least 3 finite points and a
/// non-zero area, no edge crosses or touches another edge (of its own ring or of another) except its
/// two neighbours at their shared end points, and every parent index is in range with holes inside
/// outer rings and outer rings inside holes (or at the top level).
/// \return an empty string when valid, else a sentence naming the first problem found.
std::string validity_problem(const std::vector<Contour>& contours);

}  // namespace curvesmooth
