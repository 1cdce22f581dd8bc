#pragma once
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// Opt-in polish after the TV-L1 solve (issue 8, Options::polish_px): phi is replaced by one implicit
/// P1 heat step of its own signed distance d (sign from phi, distance exact to the zero level set),
///   (M + t K) phi = M d,  t = sigma^2 / 2,
/// with M the lumped mass (dual areas) and K the P1 stiffness, natural (Neumann) boundary. Heat flow on a
/// signed distance is a Gaussian smoothing of it: the zero level set moves by about curvature * t and
/// wiggles well below sigma are removed. sigma in normalized units; sigma <= 0 or no zero level set: no-op.
/// \throw SolverError when the linear solve fails.
void polish_level_set(const FlatMesh& mesh, std::vector<double>& phi, double sigma);

}  // namespace curvesmooth
