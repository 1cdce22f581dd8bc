#include "baselines/grid_flow.hpp"

#include "level_set/flow.hpp"
#include "seconds_since.hpp"

#include <curvesmooth/errors.hpp>

#include <chrono>
#include <cmath>

namespace curvesmooth::baselines {

std::vector<Vec2> grid_points(const Grid& grid) {
  std::vector<Vec2> point(grid.node_count());
  for (int j = 0; j <= grid.ny; ++j)
    for (int i = 0; i <= grid.nx; ++i) point[grid.index(i, j)] = grid.point(i, j);
  return point;
}

FlatMesh grid_flat_mesh(const Grid& grid) {
  std::vector<TriangleVertices> triangle;
  triangle.reserve(2 * static_cast<std::size_t>(grid.nx) * grid.ny);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const int a = grid.index(i, j), b = grid.index(i + 1, j), c = grid.index(i + 1, j + 1), d = grid.index(i, j + 1);
      triangle.push_back({a, b, c});
      triangle.push_back({a, c, d});
    }
  return make_flat_mesh(grid.nx * grid.h, grid.ny * grid.h, grid_points(grid), std::move(triangle));
}

namespace {

// Grid functional that the forward-Euler step descends (see the header).
double grid_functional(const Grid& grid, const std::vector<double>& phi, const std::vector<double>& psi0,
                       double lambda, double eps) {
  const double inverse_h = 1.0 / grid.h;
  double tv = 0.0, fidelity = 0.0;
  for (int j = 0; j <= grid.ny; ++j)
    for (int i = 0; i <= grid.nx; ++i) {
      const int k = grid.index(i, j);
      const double dx = i < grid.nx ? (phi[k + 1] - phi[k]) * inverse_h : 0.0;
      const double dy = j < grid.ny ? (phi[k + grid.nx + 1] - phi[k]) * inverse_h : 0.0;
      tv += std::sqrt(dx * dx + dy * dy + eps);
      fidelity += std::abs(phi[k] - psi0[k]);
    }
  return grid.h * grid.h * (tv + lambda * fidelity);
}

}  // namespace

GridFlowResult solve_grid_flow(const Grid& grid, const std::vector<double>& psi0, double lambda,
                               std::vector<double>& phi, const GridFlowSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const int n = grid.node_count();
  const int row = grid.nx + 1;
  const double h = grid.h, inverse_h = 1.0 / h, eps = settings.eps;
  GridFlowResult result;
  result.dt = settings.dt_factor * h * h;
  const double dt = result.dt;
  const double window = settings.window > 0 ? settings.window : steady_window(lambda, dt);
  const long window_steps = std::max(1L, static_cast<long>(std::ceil(window / dt)));
  std::vector<double> fx(n), fy(n);
  double previous = grid_functional(grid, phi, psi0, lambda, eps);
  while (result.steps < settings.max_steps) {
    // F = D+ phi / sqrt(|D+ phi|^2 + eps) at every node; 0 across the far sides (Neumann).
    for (int j = 0; j <= grid.ny; ++j) {
      const bool top = j == grid.ny;
      for (int i = 0; i <= grid.nx; ++i) {
        const int k = j * row + i;
        const double dx = i < grid.nx ? (phi[k + 1] - phi[k]) * inverse_h : 0.0;
        const double dy = !top ? (phi[k + row] - phi[k]) * inverse_h : 0.0;
        const double inverse = 1.0 / std::sqrt(dx * dx + dy * dy + eps);
        fx[k] = dx * inverse;
        fy[k] = dy * inverse;
      }
    }
    // Backward differences of F (zero flux before the first node), minus the fidelity.
    for (int j = 0; j <= grid.ny; ++j)
      for (int i = 0; i <= grid.nx; ++i) {
        const int k = j * row + i;
        const double divergence = (fx[k] - (i > 0 ? fx[k - 1] : 0.0) + fy[k] - (j > 0 ? fy[k - row] : 0.0)) * inverse_h;
        const double d = phi[k] - psi0[k];
        phi[k] += dt * (divergence - lambda * d / (std::abs(d) + eps));
      }
    ++result.steps;
    if (result.steps % window_steps == 0) {
      const double current = grid_functional(grid, phi, psi0, lambda, eps);
      if (!std::isfinite(current)) throw SolverError("grid flow: phi became non-finite");
      if (std::abs(previous - current) < settings.tol * std::abs(current)) {
        result.steady = true;
        break;
      }
      previous = current;
    }
  }
  result.functional = grid_functional(grid, phi, psi0, lambda, eps);
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace curvesmooth::baselines
