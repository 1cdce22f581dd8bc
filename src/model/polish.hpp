#pragma once
#include "geometry/polyline.hpp"
#include "mesh/flat_mesh.hpp"

#include <limits>
#include <vector>

namespace curvesmooth {

/// The polish's way back to the mesh (docs/SPEC.md, "The polish"): phi becomes the signed distance to
/// `rings`, the flowed curve (model/curve_flow.hpp), negative where the rings' winding number is positive (a
/// union where two rings overlap; holes wind back to 0), with the rings' pieces along the sides of [0, width] x
/// [0, height] (within side_tolerance) left out of the distance, since they are the image's edge and not a
/// boundary. It is then clamped to within max_shift of phi's own signed distance, so the zero set ends at most
/// max_shift from where the solve put it: a tip the flow pulled back further stays at max_shift.
/// Those values are computed within `reach` (> max_shift) of phi's zero set, the reach doubling until it holds every
/// triangle whose corners' new values differ in sign; beyond it phi is reach times the sign of the old phi, which is
/// the new value's sign there (the clamp keeps it within max_shift of the old distance). So the sign at every point
/// and the values on every triangle the new zero set crosses are the exact ones: what a raster, a zero contour or an
/// interpolation's sign reads. Infinite reach: the values everywhere.
/// Lengths normalized. No rings, or only sides: phi is left as it is.
void phi_from_rings(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<Polyline>& rings,
                    double max_shift, double width, double height, double side_tolerance,
                    double reach = std::numeric_limits<double>::infinity());

/// Speed factor of the polish near sharp turns (issue 8), per point:
/// w(x) = min(1, (d(x) / radius)^2), d(x) = distance to the nearest of `centres`, so the flow that
/// evens out the wiggle stops at a tip, where it would pull it back, and has its full strength `radius`
/// away. 1 everywhere without centres. A bucket grid of cell `radius` keeps it to about one pass.
std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius);

}  // namespace curvesmooth
