#pragma once
#include "mesh/flat_mesh.hpp"
#include "model/model_settings.hpp"

#include <limits>
#include <vector>

namespace curvesmooth {

/// The polish after the TV-L1 solve (issue 8, Options::polish_px): phi is replaced by a heat flow of
/// its own signed distance d (sign from phi, distance exact to the zero level set) for time
/// t = sigma^2 / 2, in `steps` implicit steps
///   (M + (t / steps) K_w) u_{j+1} = M u_j,  u_0 = d,
/// with M the lumped mass (dual areas) and K_w the P1 stiffness with diffusivity w per triangle (the
/// mean of `diffusivity` at its vertices; empty = 1 everywhere), natural (Neumann) boundary. Heat flow
/// on a signed distance is a Gaussian smoothing of it: the zero level set moves by about
/// curvature * t * w and wiggles well below sigma are removed; w = 0 near a corner keeps it sharp.
/// The flow starts from d truncated to [-truncate, truncate]. Near a straight piece of curve that changes
/// nothing (the truncated ramp is odd about it), but across a part thinner than the Gaussian the two
/// sides no longer see each other's far distances: heat flow of |x| - a lifts the middle of a strip by
/// 0.8 sigma and thins it, of the truncated ramp by far less. The result is clamped to
/// [d - max_shift, d + max_shift], so the zero level set moves by at most max_shift: parts thinner than
/// 2 max_shift may vanish, thicker ones never do, and no tip is cut deeper.
/// sigma, max_shift and truncate in normalized units; sigma <= 0 or no zero level set: no-op.
/// \throw SolverError when the linear solve fails.
void polish_level_set(const FlatMesh& mesh, std::vector<double>& phi, double sigma, double max_shift,
                      const std::vector<double>& diffusivity = {},
                      double truncate = std::numeric_limits<double>::infinity(),
                      int steps = model_settings().polish.steps);

/// Diffusivity of the polish near sharp turns (issue 8), per point:
/// w(x) = min(1, (d(x) / radius)^2), d(x) = distance to the nearest of `centres`, so the heat flow that
/// evens out the wiggle stops at a tip, where it would round it off, and has its full strength `radius`
/// away. 1 everywhere without centres. A bucket grid of cell `radius` keeps it to about one pass.
std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius);

}  // namespace curvesmooth
