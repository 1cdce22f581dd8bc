#pragma once
#include "mesh/finest_size.hpp"
#include "level_set/signed_distance.hpp"
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// How the first mesh is graded to the data (SPEC.md section 5, "The first mesh").
struct GradingRule {
  FinestSize finest;      // the finest size at each point, in the mesh's units
  double slope = 0.5;     // growth of the size with |psi0| outside the finest band: min(1 / c, gradation - 1)
  double margin = 0.5;    // the finest band reaches this many min_size beyond c min_size
};

/// The first mesh of the adaptive loop, graded to the data before any solve.
struct FirstMesh {
  FlatMesh mesh;
  std::vector<double> size, psi0;  // per vertex of mesh: its size and its exact psi0
  double floor = 0.0;  // its scale of rule.finest's fine size: that size, or a power of two above it over the budget
};

/// The near-uniform mesh of size h0 refined by red-green refinement (mesh/red_green.hpp) to the sizes
/// h = max(f, slope (|psi0| - margin f)), f the finest size at the vertex, never above the coarse mesh's own, each
/// new vertex's taken at its exact psi0. That is a fixed point of the halving rule (no vertex with |psi0| < c h is
/// above its finest size) and, as |psi0| is 1-Lipschitz, graded already (|h_i - h_j| <= slope L_ij) where f is one
/// size. When the sizes ask for more than max_vertices (the loop's estimate, SPEC.md section 5) the finest sizes
/// double and the refinement starts again from the coarse mesh; at h0, the coarse mesh is returned as it is.
FirstMesh graded_first_mesh(const SignedDistance& psi, double width, double height, double h0, const GradingRule& rule,
                            double max_vertices);

}  // namespace curvesmooth
