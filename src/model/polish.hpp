#pragma once
#include "mesh/flat_mesh.hpp"

#include <limits>
#include <vector>

namespace curvesmooth {

/// Implicit steps of the polish (issue 8). One implicit Euler step damps a wiggle of wavenumber k by
/// 1 / (1 + t k^2), far less than the Gaussian's exp(-t k^2); n steps of t / n give (1 + t k^2 / n)^-n,
/// within a few per cent of the Gaussian on the wiggles that matter, for n solves.
inline constexpr int kPolishSteps = 4;

/// The default polish's guards, in units of its sigma, chosen by tools/bench_accuracy and the corner
/// tests (BENCHMARKS.md, issues 6 and 8; the truncation from the 256 px cases): the diffusivity rises from 0 at a sharp turn of the curve
/// (corners/corners.hpp, sharp_turn_points) to 1 at kPolishGuardRadius sigma from it, or with corner
/// keeping from 0 at a detected corner's peak to 1 at kPolishCornerGuardRadius sigma; the zero set
/// moves by at most kPolishMaxShift sigma.
inline constexpr double kPolishGuardRadius = 2.0;
inline constexpr double kPolishCornerGuardRadius = 3.0;
inline constexpr double kPolishTruncate = 0.5;  // the signed distance is truncated to +-0.5 sigma first

/// The default polish's scale (src/polish_solution.cpp): Options::polish_px pixels on images up to
/// kPolishReferenceSize px (longer side), the same fraction of the image above, and never more than
/// kPolishRadiusCap times the radius 2 / lambda.
inline constexpr double kPolishReferenceSize = 512.0;
inline constexpr double kPolishRadiusCap = 1.5;
inline constexpr double kPolishMaxShift = 0.3;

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
                      double truncate = std::numeric_limits<double>::infinity(), int steps = kPolishSteps);

/// Diffusivity of the polish near sharp turns (issue 8), per point:
/// w(x) = min(1, (d(x) / radius)^2), d(x) = distance to the nearest of `centres`, so the heat flow that
/// evens out the wiggle stops at a tip, where it would round it off, and has its full strength `radius`
/// away. 1 everywhere without centres. A bucket grid of cell `radius` keeps it to about one pass.
std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius);

}  // namespace curvesmooth
