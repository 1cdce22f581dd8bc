// Benchmark of the flow schemes on one fixed mesh (issue 2): the paper's explicit scheme at its
// dt = 1e-6 and at the largest stable dt (found here by a search), and the fast primal-dual scheme at the
// product's gap tolerance and at 1e-8, side by side, for a few lambdas.
// Prints steps, wall seconds (median of repeats), final energy, curve energy and time ratios.
//
//   bench_flow [H [LAMBDAS [REPEATS [STABLE_DT]]]]
//     H         uniform mesh size (default 0.01: 11875 vertices)
//     LAMBDAS   comma-separated list (default 8,20,60)
//     REPEATS   timed repeats of the primal-dual scheme; the median is printed (default 3); others run once
//     STABLE_DT skip the search and use this explicit dt
#include "level_set/energy.hpp"
#include "level_set/flow.hpp"
#include "level_set/primal_dual_flow.hpp"
#include "level_set/signed_distance.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

using Solver = std::function<FlowResult(const FlowProblem&, std::vector<double>&)>;

struct Run {
  std::string name;
  FlowResult result;
  double median_seconds = 0.0;
  double curve = 0.0;  // curve_energy(): comparable with and without re-initialization
  bool ok = true;      // false: the solver threw (diverged)
};

Run run(const std::string& name, const FlowProblem& problem, const Solver& solver, int repeats) {
  Run r;
  r.name = name;
  std::vector<double> seconds;
  std::vector<double> phi;
  for (int k = 0; k < repeats; ++k) {
    phi = problem.psi0;
    try {
      r.result = solver(problem, phi);
    } catch (const SolverError&) {
      r.ok = false;
      return r;
    }
    seconds.push_back(r.result.seconds);
  }
  std::sort(seconds.begin(), seconds.end());
  r.median_seconds = seconds[seconds.size() / 2];
  r.curve = curve_energy(problem.mesh, phi, problem.psi0, problem.lambda).total();
  return r;
}

Solver with(FlowSettings settings) {
  return [settings](const FlowProblem& p, std::vector<double>& phi) { return solve_flow(p, phi, settings); };
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

std::string dt_name(double dt) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", dt);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 0.01;
  std::vector<double> lambdas;
  {
    std::stringstream list(argc > 2 ? argv[2] : "8,20,60");
    std::string item;
    while (std::getline(list, item, ',')) lambdas.push_back(std::atof(item.c_str()));
  }
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const double given_stable_dt = argc > 4 ? std::atof(argv[4]) : 0.0;

  const Vec2 centre{0.5, 0.5};
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(centre, 0.3, 400), centre, 0.01, 7);
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const SignedDistance psi(std::vector<Polyline>{noisy});
  const std::vector<double> psi0 = psi.evaluate(mesh.point);
  double h_min = 1e9;
  for (const auto& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) h_min = std::min(h_min, distance(mesh.point[v[k]], mesh.point[v[(k + 1) % 3]]));
  std::printf("noisy circle r=0.3, noise 0.01; uniform mesh h=%g: %d vertices, %d triangles, h_min=%g; eps=1e-6\n", h,
              mesh.vertex_count(), mesh.triangle_count(), h_min);

  if (std::getenv("BENCH_PD_SWEEP")) {
    // Step scale of the primal-dual method (c = scale / lambda): steps and seconds to each gap tolerance.
    for (double lambda_value : lambdas) {
      const std::vector<double> lambda(mesh.vertex_count(), lambda_value);
      const FlowProblem problem{mesh, psi0, lambda, 1e-6};
      for (double c : {0.25, 0.5, 1.0, 2.0})
        for (double tol : {1e-4, 1e-5, 1e-6}) {
          FlowSettings s;
          s.gap_tol = tol;
          PrimalDualSettings pd;
          pd.step_scale = c;
          std::vector<double> phi = psi0;
          const FlowResult r = solve_primal_dual(problem, phi, s, pd);
          std::printf("lambda=%g scale=%g gap_tol=%g steps=%ld gap=%.2e curve=%.6f s=%.4f\n", lambda_value, c, tol, r.steps,
                      r.gap, curve_energy(mesh, phi, psi0, lambda).total(), r.seconds);
        }
    }
    return 0;
  }
  for (double lambda_value : lambdas) {
    const std::vector<double> lambda(mesh.vertex_count(), lambda_value);
    const FlowProblem problem{mesh, psi0, lambda, 1e-6};
    std::printf("\nlambda=%g: initial energy %.6f, steady window %.3g\n", lambda_value,
                energy(mesh, psi0, psi0, lambda).total(), steady_window(lambda_value, 1e-6));

    std::vector<Run> runs;
    FlowSettings fast;
    fast.scheme = Scheme::Fast;
    runs.push_back(run("fast: primal-dual", problem, with(fast), repeats));
    FlowSettings tight = fast;
    tight.gap_tol = 1e-8;
    runs.push_back(run("primal-dual, gap 1e-8", problem, with(tight), 1));
    FlowSettings paper;
    paper.scheme = Scheme::Paper;
    const Run reference = run("paper, dt=1e-6", problem, with(paper), 1);
    runs.push_back(reference);

    // Largest stable explicit dt: halve from h_min^2 (the SPEC's CFL bound) until the run reaches a
    // steady state within a step budget (below), and its curve energy
    // agrees with the dt = 1e-6 run's within 0.5 %. Past the limit the bounded flux does not blow up:
    // it chatters (checkerboard next to the zero level set), never steadies, or lands elsewhere.
    double stable_dt = given_stable_dt;
    Run best;
    for (double dt = given_stable_dt > 0 ? given_stable_dt : h_min * h_min; dt > 1e-6; dt *= 0.5) {
      FlowSettings trial = paper;
      trial.paper_dt = dt;
      // Two windows are needed, and with re-initialization a window is a whole number of periods.
      trial.max_steps = std::max(static_cast<long>(2.0 * reference.result.pseudo_time / dt), 3L * trial.reinit_every) + 1;
      const Run r = run("paper, dt=" + dt_name(dt), problem, with(trial), 1);
      const bool agrees = r.ok && r.result.steady && relative(r.curve, reference.curve) < 5e-3;
      std::printf("  search: dt=%-9s steps=%-8ld steady=%-3s curve-energy=%.6f -> %s\n", dt_name(dt).c_str(),
                  r.result.steps, r.result.steady ? "yes" : "no", r.curve, agrees ? "stable" : "rejected");
      if (agrees) {
        stable_dt = dt;
        best = r;
        break;
      }
    }
    if (stable_dt > 0) {
      best.name = "paper, best dt=" + dt_name(stable_dt);
      runs.push_back(best);
      // Same dt without re-initialization: its energy() is comparable with the fast schemes' (SPEC.md section 2).
      FlowSettings plain = paper;
      plain.paper_dt = stable_dt;
      plain.reinit_every = 0;
      runs.push_back(run("paper, best dt, no reinit", problem, with(plain), 1));
    }

    std::printf("%-28s %8s %11s %10s %11s %12s %9s %6s %9s %9s\n", "scheme", "steps", "pseudo-time", "seconds",
                "energy", "curve-energy", "dcurve", "steady", "paper/x", "best/x");
    for (const Run& r : runs) {
      if (!r.ok) {
        std::printf("%-28s diverged\n", r.name.c_str());
        continue;
      }
      std::printf("%-28s %8ld %11.4g %10.4f %11.6f %12.6f %8.3f%% %6s %9.1f %9.1f\n", r.name.c_str(), r.result.steps,
                  r.result.pseudo_time, r.median_seconds, r.result.energy, r.curve,
                  100.0 * (r.curve - reference.curve) / reference.curve, r.result.steady ? "yes" : "no",
                  reference.median_seconds / r.median_seconds,
                  stable_dt > 0 ? best.median_seconds / r.median_seconds : 0.0);
    }
  }
  return 0;
}
