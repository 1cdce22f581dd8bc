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

}  // namespace curvesmooth
