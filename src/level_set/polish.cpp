#include "level_set/polish.hpp"

#include "level_set/flow.hpp"

#include <curvesmooth/errors.hpp>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>

namespace curvesmooth {

void polish_level_set(const FlatMesh& mesh, std::vector<double>& phi, double sigma) {
  if (!(sigma > 0.0) || phi.empty()) return;
  const std::vector<double> d = distance_to_zero_set(mesh, phi);
  if (std::isinf(d[0])) return;  // no interface: nothing to smooth
  const int n = mesh.vertex_count();
  const double t = 0.5 * sigma * sigma;

  // M + t K, assembled per triangle (lower triangle only is read by the solver).
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * mesh.triangle.size() + n);
  for (int tri = 0; tri < mesh.triangle_count(); ++tri) {
    const TriangleVertices& v = mesh.triangle[tri];
    const HatGradients& g = mesh.grad_hat[tri];
    const double w = t * mesh.area[tri];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) entries.emplace_back(v[a], v[b], w * dot(g[a], g[b]));
  }
  Eigen::VectorXd rhs(n), guess(n);
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, mesh.dual_area[i]);
    guess[i] = phi[i] < 0.0 ? -d[i] : d[i];
    rhs[i] = mesh.dual_area[i] * guess[i];
  }
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());

  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower> cg;  // Lower: no OpenMP threads
  cg.setTolerance(1e-10);
  cg.setMaxIterations(std::max(500, n));
  cg.compute(matrix);
  Eigen::VectorXd result = cg.solveWithGuess(rhs, guess);
  if (cg.info() != Eigen::Success) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(matrix);
    if (ldlt.info() != Eigen::Success)
      throw SolverError("polish: heat step failed on " + std::to_string(n) + " vertices");
    result = ldlt.solve(rhs);
  }
  for (int i = 0; i < n; ++i) phi[i] = result[i];
}

}  // namespace curvesmooth
