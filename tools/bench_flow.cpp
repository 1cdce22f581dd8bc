// Benchmark of the flow schemes on one fixed mesh (issue 2): the paper's explicit scheme at its
// dt = 1e-6, at the largest stable dt, and the fast lagged-diffusivity scheme, side by side.
// Prints steps, wall seconds (median of repeats), final energy, and time ratios.
#include "level_set/energy.hpp"
#include "level_set/flow.hpp"
#include "level_set/signed_distance.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {
struct Run {
  std::string name;
  FlowResult result;
  double median_seconds;
  double curve;
};

Run run(const std::string& name, const FlowProblem& problem, const FlowSettings& settings, int repeats) {
  std::vector<double> seconds;
  FlowResult result;
  std::vector<double> phi;
  for (int r = 0; r < repeats; ++r) {
    phi = problem.psi0;
    result = solve_flow(problem, phi, settings);
    seconds.push_back(result.seconds);
  }
  std::sort(seconds.begin(), seconds.end());
  return {name, result, seconds[seconds.size() / 2], curve_energy(problem.mesh, phi, problem.psi0, problem.lambda).total()};
}
}  // namespace

int main(int argc, char** argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 0.009;
  const double lambda_value = argc > 2 ? std::atof(argv[2]) : 50.0;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const double stable_dt = argc > 4 ? std::atof(argv[4]) : 0.0;

  const Vec2 centre{0.5, 0.5};
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(centre, 0.3, 400), centre, 0.01, 7);
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const SignedDistance psi(std::vector<Polyline>{noisy});
  const std::vector<double> psi0 = psi.evaluate(mesh.point);
  const std::vector<double> lambda(mesh.vertex_count(), lambda_value);
  const FlowProblem problem{mesh, psi0, lambda, 1e-6};
  double h_min = 1e9;
  for (const auto& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) h_min = std::min(h_min, distance(mesh.point[v[k]], mesh.point[v[(k + 1) % 3]]));

  std::printf("noisy circle r=0.3, noise 0.01, lambda=%g; uniform mesh h=%g: %d vertices, %d triangles, h_min=%g\n",
              lambda_value, h, mesh.vertex_count(), mesh.triangle_count(), h_min);
  std::printf("initial energy %.6f\n", energy(mesh, psi0, psi0, lambda).total());

  std::vector<Run> runs;
  FlowSettings fast;
  fast.scheme = Scheme::Fast;
  runs.push_back(run("fast (lagged diffusivity)", problem, fast, repeats));
  FlowSettings paper;
  paper.scheme = Scheme::Paper;
  runs.push_back(run("paper, dt=1e-6", problem, paper, 1));
  if (stable_dt > 0) {
    FlowSettings best = paper;
    best.paper_dt = stable_dt;
    runs.push_back(run("paper, dt=" + std::to_string(stable_dt), problem, best, 1));
  }
  std::printf("%-30s %10s %12s %12s %12s %12s %8s %10s\n", "scheme", "steps", "pseudo-time", "seconds", "energy",
              "curve-energy", "steady", "time/fast");
  for (const Run& r : runs)
    std::printf("%-30s %10ld %12.4g %12.4f %12.6f %12.6f %8s %10.1f\n", r.name.c_str(), r.result.steps,
                r.result.pseudo_time, r.median_seconds, r.result.energy, r.curve, r.result.steady ? "yes" : "no",
                r.median_seconds / runs[0].median_seconds);
  return 0;
}
