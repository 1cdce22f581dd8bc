#include "model/polish.hpp"

#include "geometry/point_grid.hpp"

#include "level_set/flow.hpp"

#include <curvesmooth/errors.hpp>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>

namespace curvesmooth {

void polish_level_set(const FlatMesh& mesh, std::vector<double>& phi, double sigma, double max_shift,
                      const std::vector<double>& diffusivity, double truncate, int steps) {
  if (!(sigma > 0.0) || phi.empty() || steps < 1) return;
  const std::vector<double> d = distance_to_zero_set(mesh, phi);
  if (std::isinf(d[0])) return;  // no interface: nothing to smooth
  const int n = mesh.vertex_count();
  const double step_time = 0.5 * sigma * sigma / steps;

  // M + (t / steps) K_w, assembled per triangle straight into its lower triangle (all that CG and LDLT read, with
  // Eigen::Lower). A list of triplets, 9 x 16 bytes per triangle, was the peak memory of the whole run
  // (BENCHMARKS.md, "Memory"). Column j holds at most one entry per neighbour of vertex j, and its diagonal.
  Eigen::VectorXi column_size = Eigen::VectorXi::Ones(n);
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) column_size[v[k]] += 2;  // a bound: each triangle at j brings two neighbours
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.reserve(column_size);
  for (int tri = 0; tri < mesh.triangle_count(); ++tri) {
    const TriangleVertices& v = mesh.triangle[tri];
    const HatGradients& g = mesh.grad_hat[tri];
    const double w = diffusivity.empty()
                         ? 1.0
                         : (diffusivity[v[0]] + diffusivity[v[1]] + diffusivity[v[2]]) / 3.0;
    const double scale = step_time * w * mesh.area[tri];
    if (scale == 0.0) continue;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (v[a] >= v[b]) matrix.coeffRef(v[a], v[b]) += scale * dot(g[a], g[b]);
  }
  Eigen::VectorXd u(n), mass(n);
  for (int i = 0; i < n; ++i) {
    matrix.coeffRef(i, i) += mesh.dual_area[i];  // after the stiffness, in the order the triplets summed
    mass[i] = mesh.dual_area[i];
    u[i] = signed_distance_at(phi[i], d[i]);
    u[i] = std::clamp(u[i], -truncate, truncate);
  }
  matrix.makeCompressed();

  // CG with the previous step as the guess (Lower: reads one triangle, runs without OpenMP threads);
  // a sparse Cholesky factorization when CG does not converge. A relative residual of 1e-7 leaves errors
  // near 1e-7 of the image size, far below the clamp and a pixel (1e-10 cost 30 % more time on 0.5 M vertices).
  const PolishSettings& settings = model_settings().polish;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower> cg;
  cg.setTolerance(settings.cg_tolerance);
  cg.setMaxIterations(std::max(settings.cg_min_iterations, n));
  cg.compute(matrix);
  for (int j = 0; j < steps; ++j) {
    const Eigen::VectorXd rhs = mass.cwiseProduct(u);
    Eigen::VectorXd next = cg.solveWithGuess(rhs, u);
    if (cg.info() != Eigen::Success) {
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(matrix);
      if (ldlt.info() != Eigen::Success)
        throw SolverError("polish: heat step failed on " + std::to_string(n) + " vertices");
      next = ldlt.solve(rhs);
    }
    u = std::move(next);
  }
  // Where |d| > max_shift the sign of d is kept, so the zero set stays within max_shift of the old one.
  for (int i = 0; i < n; ++i) {
    const double signed_d = signed_distance_at(phi[i], d[i]);
    phi[i] = std::clamp(u[i], signed_d - max_shift, signed_d + max_shift);
  }
}

std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius) {
  std::vector<double> weight(points.size(), 1.0);
  if (centres.empty() || !(radius > 0.0)) return weight;
  const PointGrid grid(centres, radius);
  for (std::size_t i = 0; i < points.size(); ++i) {
    double nearest = radius;
    grid.nearest(points[i], &nearest);
    const double ratio = nearest / radius;
    weight[i] = ratio * ratio;
  }
  return weight;
}

}  // namespace curvesmooth
