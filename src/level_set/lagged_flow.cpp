#include "level_set/energy.hpp"
#include "level_set/flow.hpp"
#include "level_set/steady_state.hpp"

#include <curvesmooth/errors.hpp>

#include <Eigen/SparseCholesky>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace curvesmooth {

namespace {

// The stiffness pattern of a P1 mesh with, for every triangle, where each of its 9 (i, j) couplings
// sits in valuePtr(): built once per mesh so that a step refills values in place.
struct StiffnessPattern {
  Eigen::SparseMatrix<double> matrix;
  std::vector<int> slot;      // per triangle, 9 entries: slot of (v[a], v[b]) at 3 * a + b
  std::vector<int> diagonal;  // per vertex
};

StiffnessPattern build_pattern(const FlatMesh& mesh) {
  StiffnessPattern pattern;
  const int n = mesh.vertex_count();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * mesh.triangle.size());
  for (const TriangleVertices& v : mesh.triangle)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) entries.emplace_back(v[a], v[b], 1.0);
  pattern.matrix.resize(n, n);
  pattern.matrix.setFromTriplets(entries.begin(), entries.end());
  pattern.matrix.makeCompressed();

  const int* outer = pattern.matrix.outerIndexPtr();
  const int* inner = pattern.matrix.innerIndexPtr();
  auto find = [&](int row, int column) {  // column-major: column's rows are sorted
    const int* first = inner + outer[column];
    const int* last = inner + outer[column + 1];
    return static_cast<int>(std::lower_bound(first, last, row) - inner);
  };
  pattern.slot.resize(9 * mesh.triangle.size());
  for (std::size_t t = 0; t < mesh.triangle.size(); ++t)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) pattern.slot[9 * t + 3 * a + b] = find(mesh.triangle[t][a], mesh.triangle[t][b]);
  pattern.diagonal.resize(n);
  for (int i = 0; i < n; ++i) pattern.diagonal[i] = find(i, i);
  return pattern;
}

double mean_triangle_size(const FlatMesh& mesh) {
  double sum = 0.0;
  for (double a : mesh.area) sum += std::sqrt(2.0 * a);
  return mesh.area.empty() ? 1.0 : sum / static_cast<double>(mesh.area.size());
}

}  // namespace

FlowResult solve_lagged(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const FlatMesh& mesh = problem.mesh;
  const int n = mesh.vertex_count();
  const double eps = problem.eps;
  const double lambda_max = *std::max_element(problem.lambda.begin(), problem.lambda.end());
  const double window = settings.window > 0 ? settings.window : steady_window(lambda_max, settings.paper_dt);
  // The step only damps the lagged fixed-point iteration; the steady state does not depend on it.
  const double dt = settings.fast_dt > 0 ? settings.fast_dt : 1e3 * window;
  SteadyStateTest test(window, settings.tol);

  StiffnessPattern pattern = build_pattern(mesh);
  double* value = pattern.matrix.valuePtr();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  // Jacobi-preconditioned CG warm-started from the last step: measured twice as fast as a sparse
  // LDLT factorization per step on 12k vertices (bench_flow); the factorization is the fallback.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower> cg;  // Lower: no OpenMP threads (see BENCHMARKS.md)
  cg.setTolerance(1e-10);
  cg.setMaxIterations(std::max(200, n / 4));
  bool analyzed = false;
  Eigen::VectorXd rhs(n), next(n);

  // IRLS weight of the L1 fidelity, lambda / (|phi - psi0| + delta): delta starts at the mesh scale,
  // where the first steps can move the curve, and shrinks geometrically to the model's eps, so that
  // pinned parts are released quickly and the final fixed point is the model's.
  double delta = std::max(eps, 0.1 * mean_triangle_size(mesh));

  FlowResult result;
  test.steady(0.0, energy(mesh, phi, problem.psi0, problem.lambda).total());
  while (result.steps < settings.max_steps) {
    std::fill(value, value + pattern.matrix.nonZeros(), 0.0);
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      // Lagged diffusivity: the curvature operator div(grad phi / |grad phi|) with |grad phi| of the
      // last step is the P1 stiffness matrix weighted by w_T = 1 / sqrt(|g_T|^2 + eps).
      const Vec2 g = p1_gradient(mesh, t, phi);
      const double weight = mesh.area[t] / std::sqrt(dot(g, g) + eps);
      const HatGradients& grad = mesh.grad_hat[t];
      const int* slot = &pattern.slot[9 * t];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) value[slot[3 * a + b]] += weight * dot(grad[a], grad[b]);
    }
    for (int i = 0; i < n; ++i) {
      const double mass = mesh.dual_area[i];
      const double fidelity = problem.lambda[i] / (std::abs(phi[i] - problem.psi0[i]) + delta);
      value[pattern.diagonal[i]] += mass * (1.0 / dt + fidelity);
      rhs[i] = mass * (phi[i] / dt + fidelity * problem.psi0[i]);
    }
    cg.compute(pattern.matrix);
    for (int i = 0; i < n; ++i) next[i] = phi[i];
    next = cg.solveWithGuess(rhs, next);
    if (cg.info() != Eigen::Success) {
      if (!analyzed) solver.analyzePattern(pattern.matrix), analyzed = true;
      solver.factorize(pattern.matrix);
      if (solver.info() != Eigen::Success)
        throw SolverError("lagged-diffusivity step: sparse Cholesky factorization failed on " + std::to_string(n) +
                          " vertices");
      next = solver.solve(rhs);
    }
    for (int i = 0; i < n; ++i) phi[i] = next[i];
    ++result.steps;
    result.pseudo_time += dt;
    const bool continuation_done = delta <= eps;
    delta = std::max(eps, 0.5 * delta);
    if (test.due(result.pseudo_time)) {
      const double e = energy(mesh, phi, problem.psi0, problem.lambda).total();
      if (!std::isfinite(e)) throw SolverError("lagged-diffusivity step produced non-finite values");
      if (test.steady(result.pseudo_time, e) && continuation_done) {
        result.steady = true;
        break;
      }
    }
  }
  result.energy = energy(mesh, phi, problem.psi0, problem.lambda).total();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace curvesmooth
