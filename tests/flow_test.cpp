#include "level_set/energy.hpp"
#include "level_set/flow.hpp"
#include "level_set/primal_dual_flow.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

const Vec2 kCentre{0.5, 0.5};

double shortest_edge(const FlatMesh& mesh) {
  double shortest = 1e300;
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) shortest = std::min(shortest, distance(mesh.point[v[k]], mesh.point[v[(k + 1) % 3]]));
  return shortest;
}

double longest_edge(const FlatMesh& mesh) {
  double longest = 0.0;
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, distance(mesh.point[v[k]], mesh.point[v[(k + 1) % 3]]));
  return longest;
}

// Where the zero set of a kept disk of radius r may be: the P1 interpolant of the distance is within
// h_max^2 / (2 (r - h_max)) of it near the circle (Hessian norm 1 / |x - c|, |grad| = 1), plus the same
// allowance for the schemes' residual motion as the half-plane gets (a tenth of the mesh size).
double kept_disk_tolerance(const FlatMesh& mesh, double r, double h) {
  const double h_max = longest_edge(mesh);
  return h_max * h_max / (2.0 * (r - h_max)) + 0.1 * h;
}

// The disk of radius r at kCentre, solved on `mesh`: kept (one ring, on the P1 circle within
// kept_disk_tolerance) or removed (no ring).
void check_disk_kept_or_removed(const FlatMesh& mesh, const std::vector<double>& phi, double r, double h, bool kept) {
  const std::vector<Polyline> rings = zero_contour(mesh, phi);
  if (!kept) {
    CHECK(rings.empty());
    return;
  }
  REQUIRE(rings.size() == 1);
  for (const Vec2& p : rings[0]) CHECK(std::abs(distance(p, kCentre) - r) < kept_disk_tolerance(mesh, r, h));
}

// One problem on a uniform mesh of the unit square: psi0 exact at the vertices, lambda constant.
struct Setup {
  FlatMesh mesh;
  std::vector<double> psi0, lambda;
  Setup(const std::vector<Polyline>& rings, double h, double lambda_value)
      : mesh(uniform_flat_mesh(1.0, 1.0, h)),
        psi0(SignedDistance(rings).evaluate(mesh.point)),
        lambda(mesh.vertex_count(), lambda_value) {}
  FlowProblem problem() const { return FlowProblem{mesh, psi0, lambda}; }
};

// The paper's scheme at dt = 0.02 h_min^2: inside the measured stability limit of about 0.05 h^2 (SPEC
// section 3), and the steady state does not depend on dt. The default steady window, (1/lambda)^2 / 2,
// is too short for this scheme: the paper's E, which the steady test watches, is not monotone along the
// delta = 1 flow (it is not the functional the flow descends) and passes through a minimum well before the
// steady state, where a short window sees no change. 0.01 is about 20 default windows at lambda = 30.
FlowSettings paper_settings(const FlatMesh& mesh, int reinit_every) {
  FlowSettings settings;
  settings.scheme = Scheme::Paper;
  const double h_min = shortest_edge(mesh);
  settings.paper_dt = 0.02 * h_min * h_min;
  settings.reinit_every = reinit_every;
  settings.window = 0.01;
  settings.max_steps = std::lround(0.3 / settings.paper_dt);
  return settings;
}

// The product's solver (Scheme::Fast, the primal-dual method) at the product's default gap tolerance.
FlowSettings fast_settings() {
  FlowSettings settings;
  settings.scheme = Scheme::Fast;
  settings.gap_tol = Options{}.gap_tol;
  return settings;
}

// Sup over the points of rings `from` (vertices and points along their segments) of the distance to `to`.
double directed_distance(const std::vector<Polyline>& from, const std::vector<Polyline>& to) {
  std::vector<Vec2> a, b;
  for (const Polyline& ring : to)
    for (std::size_t k = 0; k < ring.size(); ++k) a.push_back(ring[k]), b.push_back(ring[(k + 1) % ring.size()]);
  const SegmentDistance distance_to(a, b);
  double worst = 0.0;
  for (const Polyline& ring : from)
    for (std::size_t k = 0; k < ring.size(); ++k)
      for (int s = 0; s < 4; ++s) {
        const Vec2 p = ring[k] + (s / 4.0) * (ring[(k + 1) % ring.size()] - ring[k]);
        worst = std::max(worst, distance_to(p));
      }
  return worst;
}

// Symmetric Hausdorff-like distance between two sets of rings (segments sampled at quarter points).
double ring_distance(const std::vector<Polyline>& a, const std::vector<Polyline>& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0.0 : 1e300;
  return std::max(directed_distance(a, b), directed_distance(b, a));
}

double max_distance_to_line(const ZeroSegments& segments, Vec2 point, Vec2 unit_normal) {
  double worst = 0.0;
  for (std::size_t k = 0; k < segments.a.size(); ++k)
    for (Vec2 p : {segments.a[k], segments.b[k]}) worst = std::max(worst, std::abs(dot(p - point, unit_normal)));
  return worst;
}

// The functional the explicit step is exactly the M^-1-gradient of (M the lumped mass): the per-vertex
// fidelity force lambda r / (|r| + eps) is the derivative of lambda (|r| - eps ln(1 + |r| / eps)), so
// F_eps = total_variation_energy - sum_i |C_i| lambda_i eps ln(1 + |r_i| / eps).
double explicit_potential(const Setup& s, const std::vector<double>& phi, double eps) {
  double correction = 0.0;
  for (int i = 0; i < s.mesh.vertex_count(); ++i)
    correction += s.mesh.dual_area[i] * s.lambda[i] * eps * std::log1p(std::abs(phi[i] - s.psi0[i]) / eps);
  return total_variation_energy(s.mesh, phi, s.psi0, s.lambda, eps) - correction;
}

// The lumped TV-L1 functional the primal-dual solver minimizes (SPEC section 3):
// P(phi) = sum_T |T| |grad phi|_T + sum_i |C_i| lambda_i |phi_i - psi0_i|.
double lumped_functional(const Setup& s, const std::vector<double>& phi) {
  double total = 0.0;
  for (int t = 0; t < s.mesh.triangle_count(); ++t) total += s.mesh.area[t] * norm(p1_gradient(s.mesh, t, phi));
  for (int i = 0; i < s.mesh.vertex_count(); ++i)
    total += s.mesh.dual_area[i] * s.lambda[i] * std::abs(phi[i] - s.psi0[i]);
  return total;
}

}  // namespace

TEST_CASE("with lambda large a straight boundary does not move", "[flow][analytic]") {
  // Chan-Esedoglu: a half-plane is a fixed point of Per + lambda |S symdiff S0| when the band it could
  // trade for length is costlier, lambda * distance to the sides >> 1 (here 40 * 0.35 = 14). In the
  // discrete problem psi0 is linear on every triangle near the line (the distance to a straight line), so
  // the curvature flux and the fidelity residual vanish at those vertices: the zero set stays put up to the
  // scheme's chatter, about dt * lambda in phi for the explicit step (3e-4 here, i.e. h / 100), and the
  // fast scheme's IRLS continuation (delta starts at a tenth of the triangle size and halves each step).
  // A tenth of the mesh size is well above those and far below one mesh layer of motion.
  const double h = 0.04;
  const Vec2 normal{-std::sin(0.3), std::cos(0.3)}, along{std::cos(0.3), std::sin(0.3)};
  const Vec2 through{0.5, 0.48};
  const Polyline below{through - 3.0 * along, through + 3.0 * along, through + 3.0 * along - 3.0 * normal,
                       through - 3.0 * along - 3.0 * normal};
  const Setup s({below}, h, 40.0);
  REQUIRE(max_distance_to_line(zero_segments(s.mesh, s.psi0), through, normal) < 1e-12);
  for (const bool paper : {false, true}) {
    INFO((paper ? "paper scheme" : "fast scheme"));
    std::vector<double> phi = s.psi0;
    const FlowResult result = paper ? solve_explicit(s.problem(), phi, paper_settings(s.mesh, 1000))
                                    : solve_flow(s.problem(), phi, fast_settings());
    CHECK(result.steady);
    CHECK(max_distance_to_line(zero_segments(s.mesh, phi), through, normal) < 0.1 * h);
    CHECK(zero_contour(s.mesh, phi).size() == 1);
  }
}

TEST_CASE("a lone disk above 2/lambda is kept and one below it is removed (fast scheme)", "[flow][analytic]") {
  // Chan-Esedoglu (SPEC section 2): critical radius 2/lambda = 0.1 at lambda = 20. Radii 1.4 and 0.7 times
  // it: the cost gap (2 pi r versus lambda pi r^2) is 30 % or more, far above the mesh's O(h^2 / r^2)
  // error on the length (r >= 3.5 h). The kept disk is itself the minimizer, so its zero set stays on the
  // P1 circle (see kept_disk_tolerance).
  const double lambda = 20.0, critical = 2.0 / lambda, h = 0.02;
  for (const double factor : {1.4, 0.7}) {
    const double r = factor * critical;
    INFO("r = " << r);
    const Setup s({synthetic::circle(kCentre, r, 256)}, h, lambda);
    std::vector<double> phi = s.psi0;
    const FlowResult result = solve_flow(s.problem(), phi, fast_settings());
    CHECK(result.steady);
    check_disk_kept_or_removed(s.mesh, phi, r, h, factor > 1.0);
  }
}

TEST_CASE("a lone disk above 2/lambda is kept and one below it is removed (paper scheme, coarse mesh)",
          "[flow][analytic]") {
  // As above on h = 0.05 (r = 0.07 is 1.4 h: still a 30 % cost gap, and the P1 length error is O(h^2/r^2)).
  const double lambda = 20.0, critical = 2.0 / lambda, h = 0.05;
  for (const double factor : {1.4, 0.7}) {
    const double r = factor * critical;
    INFO("r = " << r);
    const Setup s({synthetic::circle(kCentre, r, 256)}, h, lambda);
    std::vector<double> phi = s.psi0;
    const FlowResult result = solve_explicit(s.problem(), phi, paper_settings(s.mesh, 1000));
    // Steady is asked for only when the disk is kept: once the curve is gone E is the fidelity alone, small
    // and still drifting with phi's values, which the explicit scheme's E-based test need not call steady.
    if (factor > 1.0) CHECK(result.steady);
    check_disk_kept_or_removed(s.mesh, phi, r, h, factor > 1.0);
  }
}

TEST_CASE("the explicit step never increases the functional it descends when dt is within its descent bound",
          "[flow][identity]") {
  // The explicit step is phi <- phi - dt M^-1 grad F_eps (see explicit_potential). The descent lemma
  // guarantees F_eps(next) <= F_eps(phi) when dt <= 1/L, L the M^-1-weighted Lipschitz constant of grad F_eps:
  //  - fidelity: d/dr [r / (|r| + eps)] <= 1/eps, so L_fid <= lambda / eps;
  //  - TV: the Hessian of sqrt(|g|^2 + eps) is <= 1/sqrt(eps), so L_TV <= max_i sum_j |K_ij| / (|C_i| sqrt(eps))
  //    (Gershgorin on M^-1 K, K the P1 stiffness matrix).
  // At dt = 0.02 h_min^2 (the SPEC's stable range) dt * lambda / eps is in the hundreds: the regularized L1
  // force overshoots at every vertex where phi = psi0 and chatters with amplitude dt * lambda, so F_eps goes
  // up on about every other step (measured: relative rises up to 8e-4 on this case). Monotone decrease is
  // a property of the step within the descent bound only, so that is what is tested, at round-off.
  const double eps = 1e-6, lambda = 20.0;
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(kCentre, 0.3, 60), kCentre, 0.03, 7);
  const Setup s({noisy}, 0.05, lambda);
  std::vector<double> row_sum(s.mesh.vertex_count(), 0.0);
  for (int t = 0; t < s.mesh.triangle_count(); ++t) {
    const HatGradients g = hat_gradients(s.mesh, t);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) row_sum[s.mesh.triangle[t][a]] += s.mesh.area[t] * std::abs(dot(g[a], g[b]));
  }
  double lipschitz_tv = 0.0;
  for (int i = 0; i < s.mesh.vertex_count(); ++i)
    lipschitz_tv = std::max(lipschitz_tv, row_sum[i] / (s.mesh.dual_area[i] * std::sqrt(eps)));
  const double dt = 1.0 / (lipschitz_tv + lambda / eps);

  FlowSettings settings;
  settings.scheme = Scheme::Paper;
  settings.paper_dt = dt;
  settings.reinit_every = 0;  // re-initialization is not a descent step
  settings.window = 1e300;    // never steady: one step per call
  settings.tol = 0.0;
  settings.max_steps = 1;
  const FlowProblem problem{s.mesh, s.psi0, s.lambda, eps};
  std::vector<double> phi = s.psi0;
  double previous = explicit_potential(s, phi, eps);
  const double start = previous;
  const double pseudo_time = 1e-3;  // the noise (0.03) moves at curvature ~ 1/0.03: a visible change
  const long steps = std::lround(pseudo_time / dt);
  INFO("dt = " << dt << ", " << steps << " steps");
  long rises = 0;
  double worst = 0.0;
  for (long k = 0; k < steps; ++k) {
    solve_explicit(problem, phi, settings);
    const double current = explicit_potential(s, phi, eps);
    // Round-off: F is a sum of ~3000 terms of its own size / 1000 in double precision, so evaluating it
    // twice can differ by ~1e-13 F; 1e-12 F covers that with margin.
    if (current > previous + 1e-12 * previous) ++rises, worst = std::max(worst, current - previous);
    previous = current;
  }
  CHECK(rises == 0);
  INFO("worst rise " << worst);
  CHECK(previous < start - 1e-3 * start);  // and it does descend: the noise is being smoothed
}

TEST_CASE("the paper scheme and the fast scheme reach the same energy and the same curve", "[flow][schemes]") {
  // SPEC section 2: the problem is convex, so both schemes reach the same minimum. With reinit off the
  // explicit scheme is a gradient flow of the same functional as the fast scheme, so the paper's E of the
  // two end states agrees; re-initialization moves phi off its level sets' values (not its zero set), so
  // with reinit on only the curve energy (length + lambda |S symdiff S0|, blind to phi's values) compares.
  // Lambda 30: smoothing scale 1/lambda = 0.033, above the noise's feature size (0.03 amplitude, 0.03
  // sample spacing) and above the mesh size 0.025, so both the noise and its removal are resolved.
  const double h = 0.025, lambda = 30.0;
  struct Case {
    std::string name;
    Polyline shape;
  };
  const std::vector<Case> cases{
      {"noisy circle", synthetic::radial_noise(synthetic::circle(kCentre, 0.3, 60), kCentre, 0.03, 7)},
      {"noisy square",
       synthetic::radial_noise(synthetic::polygon({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}, 15), kCentre,
                               0.03, 7)}};
  for (const Case& c : cases) {
    INFO(c.name);
    const Setup s({c.shape}, h, lambda);
    std::vector<double> fast = s.psi0;
    const FlowResult fast_result = solve_flow(s.problem(), fast, fast_settings());
    REQUIRE(fast_result.steady);
    const std::vector<Polyline> fast_rings = zero_contour(s.mesh, fast);
    for (const int reinit : {0, 1000}) {
      INFO("reinit every " << reinit);
      std::vector<double> paper = s.psi0;
      const FlowResult paper_result = solve_explicit(s.problem(), paper, paper_settings(s.mesh, reinit));
      CHECK(paper_result.steady);
      if (reinit == 0) {
        CHECK(energy(s.mesh, paper, s.psi0, s.lambda).total() ==
              Approx(energy(s.mesh, fast, s.psi0, s.lambda).total()).epsilon(0.005));
      }
      CHECK(curve_energy(s.mesh, paper, s.psi0, s.lambda).total() ==
            Approx(curve_energy(s.mesh, fast, s.psi0, s.lambda).total()).epsilon(0.005));
      // Same minimizer: the curves differ by the schemes' stopping error, a small fraction of the mesh size.
      CHECK(ring_distance(zero_contour(s.mesh, paper), fast_rings) < 0.5 * h);
    }
  }
}

TEST_CASE("the primal-dual solver's duality gap bounds its distance to the minimum", "[flow][identity]") {
  // Weak duality: for every phi in the box and every |y_T| <= 1, P(phi) - min P <= P(phi) - D(y). So at each
  // stop of the product's solver the reported gap bounds the excess of P over a reference solved to a gap
  // a thousand times smaller (whose own excess is at most 1e-9 P: the margin below).
  const double lambda = 20.0;
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(kCentre, 0.3, 60), kCentre, 0.03, 7);
  const Setup s({noisy}, 0.02, lambda);
  FlowSettings reference_settings = fast_settings();
  reference_settings.gap_tol = 1e-9;
  std::vector<double> reference = s.psi0;
  REQUIRE(solve_flow(s.problem(), reference, reference_settings).steady);
  const double minimum = lumped_functional(s, reference);
  for (const double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    INFO("gap tolerance " << tol);
    FlowSettings settings = fast_settings();
    settings.gap_tol = tol;
    std::vector<double> phi = s.psi0;
    const FlowResult result = solve_flow(s.problem(), phi, settings);
    REQUIRE(result.steady);
    CHECK(result.gap <= tol);
    const double value = lumped_functional(s, phi);
    CHECK(value - minimum <= result.gap * value + 1e-9 * minimum);
    CHECK(value >= minimum * (1.0 - 1e-9));
  }
}

TEST_CASE("with lambda 16 times larger on one half each half keeps its own radius and the gap still bounds the "
          "distance to the minimum",
          "[flow][analytic][identity]") {
  // The solver scales each vertex's steps by its own 1 / lambda_i (SPEC section 3, "The steps"), convergent for any
  // positive scales. Two disks of radius 0.07: on the left lambda = 20 (critical radius 0.1, the disk goes), on
  // the right lambda = 320 (critical radius 0.00625, the disk is its own minimizer and stays on the P1 circle).
  // The disks are 0.18 from the jump, farther than the left one's 2 / lambda reach. Then weak duality against
  // a reference solved to a gap ten thousand times smaller.
  const double r = 0.07, h = 0.02;
  const Vec2 left{0.25, 0.5}, right{0.75, 0.5};
  Setup s({synthetic::circle(left, r, 256), synthetic::circle(right, r, 256)}, h, 20.0);
  for (int i = 0; i < s.mesh.vertex_count(); ++i)
    if (s.mesh.point[i].x >= 0.5) s.lambda[i] = 320.0;
  std::vector<double> phi = s.psi0;
  const FlowResult result = solve_flow(s.problem(), phi, fast_settings());
  REQUIRE(result.steady);
  const std::vector<Polyline> rings = zero_contour(s.mesh, phi);
  REQUIRE(rings.size() == 1);
  for (const Vec2& p : rings[0]) CHECK(std::abs(distance(p, right) - r) < kept_disk_tolerance(s.mesh, r, h));

  FlowSettings reference_settings = fast_settings();
  reference_settings.gap_tol = 1e-9;
  std::vector<double> reference = s.psi0;
  REQUIRE(solve_flow(s.problem(), reference, reference_settings).steady);
  const double minimum = lumped_functional(s, reference), value = lumped_functional(s, phi);
  CHECK(value - minimum <= result.gap * value + 1e-9 * minimum);
  CHECK(value >= minimum * (1.0 - 1e-9));
}

TEST_CASE("the duality gap is positive away from the saddle point", "[flow][identity]") {
  // At psi0 with y = 0 the gap is exactly the total variation of psi0 over P(psi0) = 1; at any pair it is >= 0.
  const Setup s({synthetic::circle(kCentre, 0.3, 60)}, 0.05, 20.0);
  const std::vector<Vec2> zero(s.mesh.triangle_count(), Vec2{0.0, 0.0});
  CHECK(relative_duality_gap(s.problem(), s.psi0, zero, 0.1) == Approx(1.0).epsilon(1e-12));
  std::vector<Vec2> unit(s.mesh.triangle_count());
  for (int t = 0; t < s.mesh.triangle_count(); ++t) unit[t] = {std::cos(0.7 * t), std::sin(0.7 * t)};
  CHECK(relative_duality_gap(s.problem(), s.psi0, unit, 0.1) >= 0.0);
}

TEST_CASE("the gap the solver stops on is the gap of the pair it returns, computed from the hat gradients",
          "[flow][identity]") {
  // The solver forms K^T y from its per-triangle records (half the opposite edges, turned); relative_duality_gap
  // from the hat gradients |T| grad(hat_k)_T. At the returned pair the two agree up to the gap's rounding floor.
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(kCentre, 0.3, 60), kCentre, 0.03, 7);
  const Setup s({noisy}, 0.01, 20.0);
  std::vector<double> phi = s.psi0;
  std::vector<Vec2> y;
  const PrimalDualSettings primal_dual;
  const FlowResult result = solve_primal_dual(s.problem(), phi, fast_settings(), primal_dual, &y);
  REQUIRE(result.steady);
  REQUIRE(static_cast<int>(y.size()) == s.mesh.triangle_count());
  const double box = primal_dual.box_factor * 2.0 / 20.0;
  const double independent = relative_duality_gap(s.problem(), phi, y, box);
  CHECK(independent >= 0.0);
  CHECK(independent <= fast_settings().gap_tol);
  CHECK(std::abs(independent - result.gap) <= 1e-9);  // the floor is about 1e-12 of P here
}

namespace {

// The product's solver on 1, 2 and 3 threads.
struct ThreadRun {
  FlowResult result;
  std::vector<double> phi;
};
std::vector<ThreadRun> runs_on_1_2_3_threads(const Setup& s) {
  std::vector<ThreadRun> runs;
  for (const int threads : {1, 2, 3}) {
    FlowSettings settings = fast_settings();
    settings.threads = threads;
    std::vector<double> phi = s.psi0;
    const FlowResult result = solve_flow(s.problem(), phi, settings);
    runs.push_back({result, phi});
  }
  return runs;
}

}  // namespace

TEST_CASE("the primal-dual solver gives the same bits for every thread count", "[flow][determinism]") {
  // Its per-vertex sums gather in a fixed order and the gap sums by fixed blocks, so the thread count changes
  // neither phi nor the step at which the gap rule stops.
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(kCentre, 0.3, 60), kCentre, 0.03, 7);
  const std::vector<ThreadRun> runs = runs_on_1_2_3_threads(Setup({noisy}, 0.01, 20.0));
  for (int k = 1; k < 3; ++k) {
    CHECK(runs[k].result.steps == runs[0].result.steps);
    CHECK(runs[k].phi == runs[0].phi);
  }
}

namespace {

// A circle whose boundary is noisy on one arc only: the gap sits on that arc after a few steps, and the rest of the
// mesh may rest between checks (the active part).
Setup arc_noise_problem() {
  const Polyline clean = synthetic::circle(kCentre, 0.3, 400);
  const Polyline noisy = synthetic::radial_noise(clean, kCentre, 0.01, 11);
  Polyline ring = clean;
  for (std::size_t k = 0; k < 40; ++k) ring[k] = noisy[k];
  return Setup({ring}, 0.005, 200.0);  // R = 2 / lambda = 0.01, two mesh sizes, as the product's finest band
}

}  // namespace

TEST_CASE("with elements at rest between checks the solver reaches the same minimum within its gap, for less work",
          "[flow][identity][active]") {
  const Setup s = arc_noise_problem();
  std::vector<double> phi = s.psi0;
  const FlowResult result = solve_primal_dual(s.problem(), phi, fast_settings());
  REQUIRE(result.steady);
  INFO("steps " << result.steps << ", sweeps " << result.sweeps);
  CHECK(result.sweeps < 0.5 * result.steps);  // the part was used, and was small

  PrimalDualSettings every_step;
  every_step.resting_share = 0.0;
  std::vector<double> whole = s.psi0;
  const FlowResult whole_result = solve_primal_dual(s.problem(), whole, fast_settings(), every_step);
  REQUIRE(whole_result.steady);
  CHECK(whole_result.sweeps == whole_result.steps);

  FlowSettings tight = fast_settings();
  tight.gap_tol = 1e-9;
  std::vector<double> reference = s.psi0;
  REQUIRE(solve_primal_dual(s.problem(), reference, tight, every_step).steady);
  const double minimum = lumped_functional(s, reference);
  for (const auto& [values, gap] : {std::pair{phi, result.gap}, std::pair{whole, whole_result.gap}}) {
    const double value = lumped_functional(s, values);
    CHECK(value - minimum <= gap * value + 1e-9 * minimum);
    CHECK(value >= minimum * (1.0 - 1e-9));
  }
}

TEST_CASE("a check of the part alone gives the gap of the whole pair it returns", "[flow][identity][active]") {
  // While a part steps, a check measures the part's triangles and vertices and sums them with the terms the resting
  // elements kept from their last check (they have not moved since). relative_duality_gap measures every term of the
  // returned pair afresh, from the hat gradients: the two agree up to the gap's rounding floor.
  const Setup s = arc_noise_problem();
  std::vector<double> phi = s.psi0;
  std::vector<Vec2> y;
  const PrimalDualSettings primal_dual;
  const FlowResult result = solve_primal_dual(s.problem(), phi, fast_settings(), primal_dual, &y);
  REQUIRE(result.steady);
  INFO("steps " << result.steps << ", checks of the part " << result.part_checks);
  REQUIRE(result.last_check_of_part);
  const double independent = relative_duality_gap(s.problem(), phi, y, primal_dual.box_factor * 2.0 / 200.0);
  CHECK(independent >= 0.0);
  CHECK(independent <= fast_settings().gap_tol);
  CHECK(std::abs(independent - result.gap) <= 1e-9);
}

TEST_CASE("with elements at rest between checks the solver gives the same bits for every thread count",
          "[flow][determinism][active]") {
  const std::vector<ThreadRun> runs = runs_on_1_2_3_threads(arc_noise_problem());
  CHECK(runs[0].result.sweeps < runs[0].result.steps);
  for (int k = 1; k < 3; ++k) {
    CHECK(runs[k].result.steps == runs[0].result.steps);
    CHECK(runs[k].result.sweeps == runs[0].result.sweeps);
    CHECK(runs[k].phi == runs[0].phi);
  }
}

TEST_CASE("stopped at the step cap while a part steps, phi is the last prox output, in the box, the same bits on "
          "1, 2 and 3 threads",
          "[flow][active][determinism]") {
  // The checks come at step 1 and then every 20 steps while a part steps: a cap of 35 ends inside a part, whose
  // stepped vertices are copied back before phi is returned.
  const Setup s = arc_noise_problem();
  const PrimalDualSettings primal_dual;
  const double box = primal_dual.box_factor * 2.0 / 200.0;
  std::vector<std::vector<double>> results;
  for (const int threads : {1, 2, 3}) {
    FlowSettings settings = fast_settings();
    settings.max_steps = 35;
    settings.threads = threads;
    std::vector<double> phi = s.psi0;
    const FlowResult result = solve_primal_dual(s.problem(), phi, settings, primal_dual);
    CHECK_FALSE(result.steady);
    CHECK(result.steps == 35);
    CHECK(result.sweeps < 35.0);  // a part stepped
    for (std::size_t i = 0; i < phi.size(); ++i) REQUIRE(std::abs(phi[i] - s.psi0[i]) <= box * (1.0 + 1e-12));
    results.push_back(phi);
  }
  CHECK(results[1] == results[0]);
  CHECK(results[2] == results[0]);
}
