#pragma once
#include "mesh/flat_mesh.hpp"

#include <curvesmooth/options.hpp>

#include <vector>

namespace curvesmooth {

/// The problem one solve works on: the mesh, the data psi0 and the per-vertex fidelity weight.
struct FlowProblem {
  const FlatMesh& mesh;
  const std::vector<double>& psi0;    // per vertex, signed distance to the input curve (negative inside)
  const std::vector<double>& lambda;  // per vertex, normalized units
  double eps = 1e-6;                  // regularization of |grad phi| and |phi - psi0| (SPEC.md section 2)
};

/// Settings of one solve to steady state.
struct FlowSettings {
  Scheme scheme = Scheme::Fast;
  double paper_dt = 1e-6;     // Scheme::Paper forward-Euler step
  int reinit_every = 1000;    // Scheme::Paper re-initialization period in steps (0 = never)
  double window = 0.0;        // steady-state window in pseudo-time; 0 = automatic (steady_window())
  double tol = 1e-4;          // Scheme::Paper: steady when |E(t) - E(t - window)| / E(t) < tol
  double gap_tol = 1e-5;      // Scheme::Fast: stop when the duality gap is below gap_tol times the functional
  long max_steps = 2000000;
  int threads = 1;            // Scheme::Fast: threads of the solver's loops; 0 = all (results are the same bits)
  double plateau_slope = 0.01;  // read after the solve (solve_on_mesh, level_set/zero_plateaus.hpp): a triangle whose
                                // values are all within this many of its smallest height of 0 is flat at the output
                                // level (|grad phi| <= 0.02 there, a fiftieth of psi0's), and its plateau is decided
                                // whole. 0.05 also caught single triangles along noisy sides (bench_accuracy 2x:
                                // 21 more wrong components); docs/SPEC.md section 5, "Plateaus at zero"
};

/// How one solve ended.
struct FlowResult {
  long steps = 0;
  double pseudo_time = 0.0;
  double energy = 0.0;  // the paper's E(phi) at the end
  double seconds = 0.0;
  bool steady = false;  // false: stopped at the step cap
  double gap = 0.0;     // primal-dual scheme: the last duality gap relative to the functional (0 for the others)
  double sweeps = 0.0;  // primal-dual scheme: the steps' work in whole-mesh steps (a step of a part counts its share)
  long part_checks = 0;  // primal-dual scheme: checks that measured the part alone (the rest at its pair of before)
  bool last_check_of_part = false;  // the last of them was the last check
};

/// Default steady-state window: the time the curvature flow takes to move a curve by the critical
/// radius scale 1/lambda, (1/lambda)^2 / 2, but at least 100 steps of the paper's dt.
double steady_window(double lambda_max, double paper_dt);

/// Evolves phi (per vertex, in place) to a steady state of the flow of SPEC.md section 2.
/// \throw SolverError when the linear solve fails or phi becomes non-finite.
/// `dual`: the primal-dual scheme's per-triangle dual variable, in (warm start) and out (see
/// solve_primal_dual); ignored by the paper's scheme.
FlowResult solve_flow(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings,
                      std::vector<Vec2>* dual = nullptr);

/// The paper's explicit scheme (SPEC.md section 3); same contract as solve_flow.
FlowResult solve_explicit(const FlowProblem& problem, std::vector<double>& phi, const FlowSettings& settings);

/// Replaces phi by the signed distance to its own zero level set, keeping the sign of phi.
void reinitialize(const FlatMesh& mesh, std::vector<double>& phi);

/// Per vertex, the exact distance to the zero level set of phi (+infinity when there is none).
std::vector<double> distance_to_zero_set(const FlatMesh& mesh, const std::vector<double>& phi);

/// Per vertex, min(exact distance to the zero level set of phi, cap[i]); the search looks no farther than
/// cap[i]. \pre cap is per vertex.
std::vector<double> distance_to_zero_set_within(const FlatMesh& mesh, const std::vector<double>& phi,
                                                const std::vector<double>& cap);
/// The same, asked in the given order of the vertices (query_order(mesh.point), for a caller that has it).
/// \pre order is a permutation of 0 .. vertex_count - 1.
std::vector<double> distance_to_zero_set_within(const FlatMesh& mesh, const std::vector<double>& phi,
                                                const std::vector<double>& cap, const std::vector<int>& order);

/// The same at the listed vertices only: min(exact distance, cap[k]) at vertices[k].
std::vector<double> distance_to_zero_set_at(const FlatMesh& mesh, const std::vector<double>& phi,
                                            const std::vector<int>& vertices, const std::vector<double>& cap);

/// The signed distance at a vertex from its phi and its distance d to the zero level set. A vertex
/// with phi exactly 0 lies on the zero set: 0, whatever d says (an isolated zero vertex bounds a
/// ring of zero area, which the distance ignores, and +d there would plant a spike of the far distance).
inline double signed_distance_at(double phi, double d) { return phi < 0.0 ? -d : phi > 0.0 ? d : 0.0; }

}  // namespace curvesmooth
