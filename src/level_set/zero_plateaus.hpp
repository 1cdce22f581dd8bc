#pragma once
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// The vertices of phi's plateaus at zero, in increasing order: those of the triangles whose three values are all
/// within `slope` times the triangle's smallest height of 0 (flat at zero: |grad phi| <= 2 slope there, and phi is 0
/// to within that; docs/SPEC.md section 5, "Plateaus at zero"). On them the zero level set of a solved phi is the
/// solver's rounding, not a curve the mesh can resolve: the lumped L1 fidelity pins a near-critical blob's flat top
/// at a value psi0 takes at many vertices, and 0 is one wherever vertices lie on the data's boundary.
std::vector<int> zero_plateau_vertices(const FlatMesh& mesh, const std::vector<double>& phi, double slope);

/// Decides each plateau at zero whole (docs/SPEC.md section 5, "Plateaus at zero"): the plateaus are the connected
/// sets of zero_plateau_vertices' triangles (through shared vertices, and through any triangle at two of them), and
/// each goes to the side, inside (phi < 0) or outside, whose curve energy (Per + lambda |S symmetric-difference S0|
/// over the triangles at its vertices, cut exactly from the P1 functions) is lower; a tie goes outside. Its vertices
/// keep |phi| (at least 1e-12), so phi moves by at most twice the flat values. \return how many plateaus.
int decide_zero_plateaus(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<double>& psi0,
                         const std::vector<double>& lambda, double slope);

}  // namespace curvesmooth
