#include "level_set/primal_dual_flow.hpp"

#include "bucket_table.hpp"
#include "level_set/active_part.hpp"
#include "level_set/energy.hpp"
#include "level_set/spin_then_sleep_barrier.hpp"
#include "seconds_since.hpp"
#include "uninitialized_vector.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include <omp.h>

namespace curvesmooth {

namespace {

// Elements per partial sum of the gap, fixed so that the sums do not depend on the threads; also the unit a thread
// takes, so small enough to share a mesh of some 10000 triangles evenly (4096 left 2 threads 10 to 17 % slower).
constexpr int kSumBlock = 1024;

// The box half-width B: box_factor times the continuum bound 2 / lambda_min on |phi* - psi0|.
double box_half_width(const std::vector<double>& lambda, double box_factor) {
  const double lambda_min = *std::min_element(lambda.begin(), lambda.end());
  return box_factor * 2.0 / lambda_min;
}

// A part with more triangles than this share of the mesh's is not worth its selection and copies: the whole mesh
// steps. Past this share of hot elements the ring makes the part larger than that, and the selection is not tried.
// Measured since the checks of the part (BENCHMARKS.md, session 21): 4 % / 0.5 against 15 % / 0.8, the labels'
// background solve 12.4 -> 10.8 s (its hot share falls from 25 to 5 %), the labels 23.5 -> 20.7 s, the nucleus tile
// and the scenes the same within 4 %. (With every check of the whole mesh, a part of 40 to 90 % of the labels'
// background took 1.5 times as long as the whole mesh's steps.)
constexpr double kLargestHotShare = 0.15, kLargestPartShare = 0.8;

// Vertex i's term of D(y): min over |d| <= B of q (psi0 + d) + w |d|, at d = 0 when |q| <= w, else at the
// box's end. The solver's loop and relative_duality_gap both use it.
inline double dual_term(double q, double psi0, double w, double box) {
  return q * psi0 - box * std::max(0.0, std::abs(q) - w);
}

// The blocks of kSumBlock triangles and of kSumBlock vertices that hold an element of the part, in increasing order.
// marked: one zero byte per vertex block, left zero.
void blocks_of_part(const ActivePart& part, std::vector<int>& triangle_blocks, std::vector<int>& vertex_blocks,
                    std::vector<std::uint8_t>& marked) {
  triangle_blocks.clear();
  for (const int t : part.triangles())  // in the whole mesh's order
    if (triangle_blocks.empty() || triangle_blocks.back() != t / kSumBlock) triangle_blocks.push_back(t / kSumBlock);
  vertex_blocks.clear();
  for (const int i : part.vertices()) marked[i / kSumBlock] = 1;  // the resting ones are not in order
  for (int block = 0; block < static_cast<int>(marked.size()); ++block)
    if (marked[block]) vertex_blocks.push_back(block), marked[block] = 0;
}

// q_i = (K^T y)_i, gathered over vertex i's (triangle, corner) pairs in the CSR first / corner (as 4 t + k).
inline double k_transpose_y(const int* first, const int* corner, const TriangleDual* record, int i) {
  double q = 0.0;
  for (int e = first[i]; e < first[i + 1]; ++e) {
    const TriangleDual& r = record[corner[e] >> 2];
    const Vec2 w = r.weighted[corner[e] & 3];
    q += r.y.x * w.x + r.y.y * w.y;
  }
  return q;
}

// Gives the vectors' memory back.
template <class... Vectors>
void release(Vectors&... vectors) {
  ((vectors = Vectors()), ...);
}

double relative_gap(double primal, double dual) { return (primal - dual) / std::max(primal, 1e-300); }

// The gap the sums can resolve. P and D are each summed term by term in blocks of kSumBlock, then block by block,
// so each carries a rounding error of at most (kSumBlock + blocks) eps times the sum of its terms' magnitudes
// (the recursive-summation bound; a term itself is a few products, inside the same bound's slack). Of P - D,
// only the part above that floor is a distance to the minimum: on a mesh where phi is constant (a curve far
// outside the image, psi0 capped), P is 1e-16 of pure rounding and the relative gap stayed 1 for ever.
double resolvable_relative_gap(double primal, double dual, double magnitude, int blocks) {
  const double floor = (kSumBlock + blocks) * std::numeric_limits<double>::epsilon() * magnitude;
  return std::max(0.0, primal - dual - floor) / std::max(primal, floor + 1e-300);
}

// P(phi) and D(y) of the boxed problem (see relative_duality_gap), given q = K^T y.
struct GapTerms {
  double primal = 0.0, dual = 0.0;
};

GapTerms gap_terms(const FlowProblem& problem, const std::vector<double>& phi, const std::vector<double>& q,
                   double box) {
  const FlatMesh& mesh = problem.mesh;
  GapTerms terms;
  for (int t = 0; t < mesh.triangle_count(); ++t) terms.primal += mesh.area[t] * norm(p1_gradient(mesh, t, phi));
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const double w = mesh.dual_area[i] * problem.lambda[i];
    terms.primal += w * std::abs(phi[i] - problem.psi0[i]);
    terms.dual += dual_term(q[i], problem.psi0[i], w, box);
  }
  return terms;
}

}  // namespace

double relative_duality_gap(const FlowProblem& problem, const std::vector<double>& phi, const std::vector<Vec2>& y,
                            double box) {
  const FlatMesh& mesh = problem.mesh;
  std::vector<double> q(mesh.vertex_count(), 0.0);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const HatGradients grad = hat_gradients(mesh, t);
    for (int k = 0; k < 3; ++k) q[mesh.triangle[t][k]] += mesh.area[t] * dot(y[t], grad[k]);
  }
  const GapTerms terms = gap_terms(problem, phi, q, box);
  return relative_gap(terms.primal, terms.dual);
}

// The saddle-point form: min over phi in the box, max over |y_T| <= 1 of <K phi, y> + F(phi), where
// (K phi)_T = |T| g_T (per triangle, 2 components) and F(phi) = sum_i w_i |phi_i - psi0_i|, w_i = |C_i| lambda_i.
// K^T y at vertex i is sum over T at i of |T| y_T . grad(hat_i)_T, minus the curvature flux of SPEC.md
// section 3 when y_T = n_T. Pock-Chambolle diagonal steps (alpha = 1) applied to phi = diag(c) u, with
// a_Tk = |T| |grad(hat_k)_T|: tau_i = c_i / sum_{T at i} a_Ti, sigma_T = 1 / sum_k a_Tk c_k; then
// ||Sigma^1/2 K C Tau'^1/2|| <= 1 and the iteration converges for any c_i > 0. K^T y is O(|T| |grad hat|), so a
// primal step moves phi_i by about c_i (normalized length): c_i = step_scale / lambda_i matches the step to the
// distance phi_i may travel, 2 / lambda_i, at every vertex (docs/SPEC.md, "Duality gap"). One c for all, read
// at lambda_max, shrank every step where a thin part or a corner raised lambda locally.
FlowResult solve_primal_dual(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                             const PrimalDualSettings& primal_dual, std::vector<Vec2>* dual) {
  const auto start = std::chrono::steady_clock::now();
  const FlatMesh& mesh = problem.mesh;
  const int n = mesh.vertex_count(), triangles = mesh.triangle_count();
  if (triangles >= (1 << 29))
    throw SolverError("mesh of " + std::to_string(triangles) + " triangles is over the solver's 2^29 (lower max_vertices)");
  const double box = box_half_width(problem.lambda, primal_dual.box_factor);
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();

  // Per triangle, y_T and the operator's |T| grad(hat_k)_T (half the opposite edge, turned: turned_opposite_edge) in
  // one cache line, which is what the loops are bound by: the dual step streams them, and the primal step's K^T y
  // reads one line per (triangle, corner) pair where three arrays cost three (measured 1.4 times faster a step).
  // And the dual step sigma_T = 1 / sum_k c_k a_Tk, a_Tk = |T| |grad(hat_k)_T|.
  // The setup's loops run on the solve's team, which first writes every large array (UninitializedVector: its
  // pages are cleared where first touched, on the threads that use them) and gives the same bits for any team.
  const int triangle_blocks = (triangles + kSumBlock - 1) / kSumBlock, vertex_blocks = (n + kSumBlock - 1) / kSumBlock;
  // A thread without a whole block of triangles would only wait, so the team is at most the block count.
  const int team_size = std::max(1, std::min(threads, triangle_blocks));
  UninitializedVector<TriangleDual> record(triangles);
  UninitializedVector<double> dual_step(triangles);
  // Per vertex: the step scale c_i, tau_i, the shrink tau_i w_i, and the over-relaxed phi_bar = 2 phi_new - phi_old.
  // Over-relaxed iterates (Condat 2013; Chambolle and Pock 2016): each half-step's prox output (xi for phi, the
  // projected q for y) is taken rho of the way from the current iterate. phi holds the relaxed iterate, xi the
  // prox output, which is the feasible one (inside the box).
  UninitializedVector<double> c(n), tau(n), shrink(n), phi_bar(n), phi_checked(n), xi(n), variation_weight(n);
#pragma omp parallel for num_threads(team_size) schedule(static)
  for (int i = 0; i < n; ++i) {
    c[i] = primal_dual.step_scale / problem.lambda[i];
    phi[i] = std::clamp(phi[i], problem.psi0[i] - box, problem.psi0[i] + box);
    phi_bar[i] = xi[i] = phi[i];
  }
  const bool warm = dual && static_cast<int>(dual->size()) == triangles;
#pragma omp parallel for num_threads(team_size) schedule(static)
  for (int t = 0; t < triangles; ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    TriangleDual& r = record[t];
    for (int k = 0; k < 3; ++k) r.weighted[k] = 0.5 * turned_opposite_edge(mesh, t, k);
    dual_step[t] = 1.0 / (c[v[0]] * norm(r.weighted[0]) + c[v[1]] * norm(r.weighted[1]) + c[v[2]] * norm(r.weighted[2]));
    // Warm start: the given dual, else the regularized normal of the initial phi, whose divergence is the
    // flow's curvature.
    if (warm) {
      r.y = (*dual)[t];
    } else {
      const Vec2 g = p1_gradient(mesh, t, phi);
      r.y = g / std::sqrt(dot(g, g) + problem.eps);
    }
  }
  // K^T y gathered per vertex (CSR over the (triangle, corner) pairs at each vertex, as 4 t + k, in triangle order),
  // so that the per-vertex loop runs in parallel with no races and sums in the same order for every thread count.
  // 4 t + k must fit an int: below 2^29 triangles (some 50 GB of mesh and solver; refused, not wrapped).
  BucketTable<int> corners = bucket_table<int>(
      n, triangles, [&](int t, auto&& add) { for (int k = 0; k < 3; ++k) add(mesh.triangle[t][k], 4 * t + k); });
  std::vector<int> first = std::move(corners.first), corner = std::move(corners.entries);
  // sum over T at i of |T| |grad(hat_i)_T|, in triangle order: |phi_i| times it bounds vertex i's share of the TV
  // terms' magnitudes, for the gap's rounding floor; tau_i = c_i over it.
#pragma omp parallel for num_threads(team_size) schedule(static)
  for (int i = 0; i < n; ++i) {
    double weight = 0.0;
    for (int e = first[i]; e < first[i + 1]; ++e) weight += norm(record[corner[e] >> 2].weighted[corner[e] & 3]);
    variation_weight[i] = weight;
    tau[i] = c[i] / weight;
    shrink[i] = tau[i] * mesh.dual_area[i] * problem.lambda[i];
  }
  // The gap's sums, by fixed blocks summed in block order: the same bits for every thread count.
  std::vector<double> variation_sum(triangle_blocks), fidelity_sum(vertex_blocks), dual_sum(vertex_blocks),
      magnitude_sum(vertex_blocks);
  // Every element's terms at its last check. An element at rest keeps its pair, so its terms hold until it steps
  // again: a check while the part steps measures the part alone and sums these (docs/SPEC.md section 3, "Checks of
  // the part").
  UninitializedVector<double> triangle_variation(triangles), vertex_fidelity(n), vertex_dual(n), vertex_magnitude(n);
  // The local gaps' classes at the last check, and the part that steps until the next one.
  std::vector<std::uint8_t> triangle_class(triangles), vertex_class(n);
  ActivePart part(n);
  const StepArrays whole{mesh.triangle.data(), record.data(), dual_step.data(), first.data(), corner.data(),
                         phi.data(), xi.data(), phi_bar.data(), problem.psi0.data(), tau.data(), shrink.data()};

  // One parallel region for the whole solve, each thread on a fixed range of blocks, with our own barrier between
  // the half-steps: libgomp's joins spin long before they sleep, which made 2 threads slower than 1 on a loaded
  // machine.
  SpinThenSleepBarrier barrier;  // sized inside the region, to the team the runtime gives
  std::vector<ClassCounts> class_counts(team_size);
  // The blocks of the gap's sums that hold an element of the part: what a check of the part sums again.
  std::vector<int> part_triangle_blocks, part_vertex_blocks;
  std::vector<std::uint8_t> vertex_block_marked(vertex_blocks);
  FlowResult result;
  result.gap = 1.0;
  std::atomic<bool> non_finite{false};
#pragma omp parallel num_threads(team_size)
  {
    const int member = omp_get_thread_num(), team = omp_get_num_threads();
#pragma omp single
    barrier.reset(team);  // the runtime may give fewer threads than asked (nested regions)
    const auto share = [&](int count) { return share_of(count, member, team); };  // this member's range
    const auto [triangle_begin, triangle_end] = share(triangle_blocks);
    const auto [vertex_begin, vertex_end] = share(vertex_blocks);
    ClassCounts& counts = class_counts[member];
    // A check of the whole mesh counts every element's class; a check of the part counts the changes, which it adds
    // to the counts of the check before (integers: the same for every thread count).
    bool counting_changes = false;
    ClassCounts all{};
    // Vertex i's terms of the gap at the pair (x, y), given q = K^T y: its fidelity term of P, its term of D, their
    // magnitudes (for the rounding floor of the gap) and the class of its local gap; x is kept in phi_checked.
    const auto measure_vertex = [&](int i, double q, double x) {
      const double psi0 = problem.psi0[i], w = mesh.dual_area[i] * problem.lambda[i];
      const double fit = w * std::abs(x - psi0);
      vertex_fidelity[i] = fit;
      vertex_dual[i] = dual_term(q, psi0, w, box);
      vertex_magnitude[i] =
          (variation_weight[i] + w) * std::abs(x) + w * std::abs(psi0) + std::abs(q) * (std::abs(psi0) + box) + w * box;
      phi_checked[i] = x;
      const std::uint8_t level = gap_class(fit + q * (x - psi0) + box * std::max(0.0, std::abs(q) - w));
      if (counting_changes) --counts[vertex_class[i]];
      vertex_class[i] = level;
      ++counts[level];
    };
    long steps = 0, next_check = 0, part_checks = 0;
    double gap = 1.0, sweeps = 0.0;
    bool steady = false, in_part = false, last_check_of_part = false;
    while (steps < settings.max_steps) {
      const bool check = steps == next_check;
      counting_changes = check && in_part;
      if (check) counts.fill(0);
      // A check steps with rho = 1, so that the pair it measures, (xi, y), is the prox outputs: inside the box and
      // the unit balls, where the gap bounds the distance to the minimum (an over-relaxed y may leave the ball).
      const double rho = check ? 1.0 : primal_dual.relaxation;
      // The arrays' pointers as locals, which the compiler keeps in registers (read through the struct, they were
      // read again after every store: 15 % a step).
      const StepArrays& arrays = in_part ? part.arrays() : whole;
      const TriangleVertices* const triangle_vertices = arrays.triangle;
      TriangleDual* const dual_of = arrays.record;
      const double *const sigma = arrays.dual_step, *const psi0_of = arrays.psi0, *const tau_of = arrays.tau,
                   *const shrink_of = arrays.shrink;
      const int *const first_of = arrays.first, *const corner_of = arrays.corner;
      double *const phi_of = arrays.phi, *const xi_of = arrays.xi, *const phi_bar_of = arrays.phi_bar;
      const int stepped = in_part ? part.stepped_count() : n;
      // Triangle t's dual ascent with projection onto the unit ball; on a check, its TV term of P(phi) and the class
      // of its local gap |T| (|grad xi| - y . grad xi).
      const auto dual_ascent = [&](int t) {
        const TriangleVertices& v = triangle_vertices[t];
        TriangleDual& r = dual_of[t];
        const Vec2* w = r.weighted.data();
        const double s = sigma[t];
        const double f0 = phi_bar_of[v[0]], f1 = phi_bar_of[v[1]], f2 = phi_bar_of[v[2]];
        double qx = r.y.x + s * (f0 * w[0].x + f1 * w[1].x + f2 * w[2].x);
        double qy = r.y.y + s * (f0 * w[0].y + f1 * w[1].y + f2 * w[2].y);
        // The projection without a branch (a factor of exactly 1 inside the ball changes no bit): inside and
        // outside mix along the band, where a branch is mispredicted.
        const double length2 = qx * qx + qy * qy;
        const double inverse = length2 > 1.0 ? 1.0 / std::sqrt(length2) : 1.0;
        qx *= inverse, qy *= inverse;
        r.y = {r.y.x + rho * (qx - r.y.x), r.y.y + rho * (qy - r.y.y)};  // q: the projected ascent
        if (!check) return;
        // The part keeps xi for its stepped vertices only; at its resting ones xi is their phi_bar.
        const auto xi_at = [&](int k) { return k < stepped ? xi_of[k] : phi_bar_of[k]; };
        const double x0 = xi_at(v[0]), x1 = xi_at(v[1]), x2 = xi_at(v[2]);
        const double gx = x0 * w[0].x + x1 * w[1].x + x2 * w[2].x;
        const double gy = x0 * w[0].y + x1 * w[1].y + x2 * w[2].y;
        const double variation = std::sqrt(gx * gx + gy * gy);  // |T| |grad phi|_T
        const int whole_t = in_part ? part.triangles()[t] : t;
        const std::uint8_t level = gap_class(variation - (r.y.x * gx + r.y.y * gy));
        if (counting_changes) --counts[triangle_class[whole_t]];
        triangle_class[whole_t] = level;
        triangle_variation[whole_t] = variation;
        ++counts[level];
      };
      // Vertex i's q = K^T y; on a check, its fidelity and dual terms of the gap at the current phi (kept in
      // phi_checked) and the class of its local gap; then the primal descent and the prox of tau_i w_i |. - psi0_i|
      // on the box (a shrink toward psi0, then a clamp).
      const auto primal_descent = [&](int i) {
        const double q = k_transpose_y(first_of, corner_of, dual_of, i);
        const double old = phi_of[i] + rho * (xi_of[i] - phi_of[i]), psi0 = psi0_of[i];  // the relaxed iterate
        if (check) measure_vertex(in_part ? part.vertices()[i] : i, q, old);
        const double moved = old - tau_of[i] * q - psi0;
        // The shrink toward psi0 as moved - clamp(moved, -shrink, shrink): the same bits as its three cases
        // (moved - (-shrink) is moved + shrink, moved - moved is +0), without their branches.
        const double residual = moved - std::clamp(moved, -shrink_of[i], shrink_of[i]);
        xi_of[i] = psi0 + std::clamp(residual, -box, box);
        phi_of[i] = old;
        phi_bar_of[i] = 2.0 * xi_of[i] - old;
      };
      if (in_part) {
        const auto [begin, end] = share(part.triangle_count());
        for (int t = begin; t < end; ++t) dual_ascent(t);
        barrier.wait();
        const auto [first_vertex, last_vertex] = share(part.stepped_count());
        for (int i = first_vertex; i < last_vertex; ++i) primal_descent(i);
      } else {
        for (int t = triangle_begin * kSumBlock, end = std::min(triangles, triangle_end * kSumBlock); t < end; ++t)
          dual_ascent(t);
        barrier.wait();
        for (int i = vertex_begin * kSumBlock, end = std::min(n, vertex_end * kSumBlock); i < end; ++i)
          primal_descent(i);
      }
      barrier.wait();
      ++steps;
      sweeps += in_part ? static_cast<double>(part.triangle_count()) / triangles : 1.0;
      const bool part_checked = in_part && check;
      if (check) last_check_of_part = part_checked;
      if (in_part && (check || steps >= settings.max_steps)) {  // back to the whole mesh
        part.copy_back(whole, member, team);
        barrier.wait();
        in_part = false;
      }
      if (part_checked) {
        ++part_checks;
        // The part's resting vertices, whose q reads triangles in and out of the part.
        const int resting = part.vertex_count() - part.stepped_count();
        const auto [begin, end] = share(resting);
        for (int k = begin; k < end; ++k) {
          const int i = part.vertices()[part.stepped_count() + k];
          measure_vertex(i, k_transpose_y(first.data(), corner.data(), record.data(), i), xi[i]);
        }
        barrier.wait();
      }
      if (!check) continue;
      // The block sums of the terms the check measured: every block on the whole mesh, the part's blocks on a part.
      const auto sum_triangle_block = [&](int block) {
        double variation = 0.0;
        for (int t = block * kSumBlock, end = std::min(triangles, t + kSumBlock); t < end; ++t)
          variation += triangle_variation[t];
        variation_sum[block] = variation;
      };
      const auto sum_vertex_block = [&](int block) {
        double fit = 0.0, dual_value = 0.0, magnitude = 0.0;
        for (int i = block * kSumBlock, end = std::min(n, i + kSumBlock); i < end; ++i)
          fit += vertex_fidelity[i], dual_value += vertex_dual[i], magnitude += vertex_magnitude[i];
        fidelity_sum[block] = fit, dual_sum[block] = dual_value, magnitude_sum[block] = magnitude;
      };
      if (part_checked) {
        const auto [first_triangle_block, last_triangle_block] = share(static_cast<int>(part_triangle_blocks.size()));
        for (int k = first_triangle_block; k < last_triangle_block; ++k) sum_triangle_block(part_triangle_blocks[k]);
        const auto [first_vertex_block, last_vertex_block] = share(static_cast<int>(part_vertex_blocks.size()));
        for (int k = first_vertex_block; k < last_vertex_block; ++k) sum_vertex_block(part_vertex_blocks[k]);
      } else {
        for (int block = triangle_begin; block < triangle_end; ++block) sum_triangle_block(block);
        for (int block = vertex_begin; block < vertex_end; ++block) sum_vertex_block(block);
      }
      barrier.wait();
      next_check = steps + primal_dual.check_every - 1;
      // Every member sums the blocks in the same order, so all take the same decision.
      double primal = 0.0, dual_total = 0.0, total_magnitude = 0.0;
      for (double v : variation_sum) primal += v;
      for (double v : fidelity_sum) primal += v;
      for (double v : dual_sum) dual_total += v;
      for (double v : magnitude_sum) total_magnitude += v;
      if (!part_checked) all.fill(0);
      for (const ClassCounts& c : class_counts)
        for (int k = 0; k < kGapClasses; ++k) all[k] += c[k];
      barrier.wait();  // the sums and counts are read before the next check overwrites them
      if (!std::isfinite(primal)) {
        non_finite = true;
        break;
      }
      const double previous_gap = gap;
      gap = resolvable_relative_gap(primal, dual_total, total_magnitude, triangle_blocks + vertex_blocks);
      if (gap <= settings.gap_tol) {
        steady = true;
        break;
      }
      if (part_checked && gap >= previous_gap) continue;  // the part made no progress: the whole mesh steps
      // Until the next check, only the elements whose local gaps are above the smallest class that leaves at most
      // resting_share of the tolerance in the others step, with a ring of neighbours; the others rest.
      const int hot =
          primal_dual.resting_share > 0.0 ? hot_class(all, primal_dual.resting_share * settings.gap_tol * primal) : 0;
      long hot_elements = 0;
      for (int c = hot; c < kGapClasses; ++c) hot_elements += all[c];
      if (hot <= 0 || hot_elements > kLargestHotShare * (n + triangles)) continue;
      part.select(mesh, triangle_class, vertex_class, hot);  // by the whole team
#pragma omp master
      blocks_of_part(part, part_triangle_blocks, part_vertex_blocks, vertex_block_marked);
      barrier.wait();
      if (part.triangle_count() > kLargestPartShare * triangles) continue;
      // The resting vertices go back to the phi their terms were measured at, so that those terms hold while they
      // rest; the stepped ones go on from the step.
      for (int block = vertex_begin; block < vertex_end; ++block)
        for (int i = block * kSumBlock, end = std::min(n, i + kSumBlock); i < end; ++i)
          if (!part.steps(i)) phi[i] = phi_bar[i] = xi[i] = phi_checked[i];
      barrier.wait();
      part.copy_in(whole, member, team);
      barrier.wait();
      in_part = true;
      next_check = steps + primal_dual.part_check_every - 1;
    }
    if (member == 0) {
      result.steps = steps, result.gap = gap, result.steady = steady, result.sweeps = sweeps;
      result.part_checks = part_checks, result.last_check_of_part = last_check_of_part;
    }
  }
  if (non_finite) throw SolverError("primal-dual solver produced non-finite values");
  // The phi the gap was measured at (y is the one it was paired with), else the last prox output, inside the box.
  const UninitializedVector<double>& answer = result.steady ? phi_checked : xi;
#pragma omp parallel for num_threads(team_size) schedule(static)
  for (int i = 0; i < n; ++i) phi[i] = answer[i];
  // The loop's arrays go before y is copied out and the energy is measured, which allocate (at 4 M vertices the
  // arrays are 0.3 GB and the copy 0.13 GB: the peak of the solve was there).
  release(corner, first, c, tau, shrink, phi_bar, phi_checked, xi, variation_weight, dual_step, triangle_class,
          vertex_class, triangle_variation, vertex_fidelity, vertex_dual, vertex_magnitude);
  part = ActivePart(0);
  if (dual) {
    dual->resize(triangles);
    for (int t = 0; t < triangles; ++t) (*dual)[t] = record[t].y;
  }
  release(record);
  result.energy = energy(mesh, phi, problem.psi0, problem.lambda).total();
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace curvesmooth
