#pragma once
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth::baselines {

/// A uniform node grid on [0, nx h] x [0, ny h]: node (i, j) at (i h, j h), i in [0, nx], j in [0, ny],
/// stored row by row (index j (nx + 1) + i). Normalized units (SPEC.md section 2).
struct Grid {
  int nx = 0;
  int ny = 0;
  double h = 0.0;
  int node_count() const { return (nx + 1) * (ny + 1); }
  int index(int i, int j) const { return j * (nx + 1) + i; }
  Vec2 point(int i, int j) const { return {i * h, j * h}; }
};

/// Node positions of `grid`, per node in the grid's order.
std::vector<Vec2> grid_points(const Grid& grid);

/// The grid split into two triangles per cell, so that the mesh tools (energy, curve_energy,
/// zero_contour) measure a grid function as its P1 interpolant.
FlatMesh grid_flat_mesh(const Grid& grid);

/// Settings of the paper's uniform-grid scheme.
struct GridFlowSettings {
  double eps = 1e-6;        // regularizes |D+ phi| and |phi - psi0| (SPEC.md section 2)
  double dt_factor = 0.05;  // dt = dt_factor * h^2: the largest stable step measured with eps = 1e-6 (SPEC.md section 3)
  double window = 0.0;      // steady-state window in pseudo-time; 0 = steady_window(lambda, dt)
  double tol = 1e-4;        // steady when the grid functional changed by less than tol (relative) over one window
  long max_steps = 100000;  // step cap
};

struct GridFlowResult {
  long steps = 0;
  double dt = 0.0;
  double seconds = 0.0;
  double functional = 0.0;  // h^2 sum sqrt(|D+ phi|^2 + eps) + lambda h^2 sum |phi - psi0| at the end
  bool steady = false;      // false: stopped at the step cap
};

/// The paper's uniform-grid reference scheme (its eq. 3, SPEC.md section 3), forward Euler:
///   phi += dt * ( Dx-(Fx) + Dy-(Fy) - lambda (phi - psi0) / (|phi - psi0| + eps) ),
///   (Fx, Fy) = D+ phi / sqrt((Dx+ phi)^2 + (Dy+ phi)^2 + eps).
/// Neumann sides: the forward difference out of the grid is 0 and the backward difference at the
/// first node sees a zero flux, so the step is the exact gradient descent of the grid functional
/// h^2 sum sqrt(|D+ phi|^2 + eps) + lambda h^2 sum |phi - psi0| (scaled by 1 / h^2).
/// No re-initialization. phi, psi0: per node, in place.
GridFlowResult solve_grid_flow(const Grid& grid, const std::vector<double>& psi0, double lambda,
                               std::vector<double>& phi, const GridFlowSettings& settings = {});

}  // namespace curvesmooth::baselines
