// Benchmark of the adaptive loop against uniform meshes (issue 3), in the shape of the paper's
// Tables 1 to 5: per uniform size and per adaptive cycle, vertices, solve and remesh seconds, energy.
// Usage: bench_adaptive [case ...]   cases: circle rectangle star (default: all)
#include "level_set/signed_distance.hpp"
#include "solve/solve_cycle.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

struct Case {
  std::string name;
  Polyline curve;
  double lambda;
};

std::vector<Case> cases() {
  const Vec2 centre{0.5, 0.5};
  std::vector<Case> all;
  // Noise as the paper made it: radial perturbation of the clean curve's points, fixed seed.
  all.push_back({"circle", synthetic::radial_noise(synthetic::circle(centre, 0.3, 400), centre, 0.01, 7), 20.0});
  // The paper's lambdas are for a domain of side 2 (SPEC.md section 6); ours is side 1, so lambda doubles.
  all.push_back({"rectangle",
                 synthetic::radial_noise(synthetic::polygon({{0.1, 0.2}, {0.9, 0.2}, {0.9, 0.8}, {0.1, 0.8}}, 100),
                                         centre, 0.01, 11),
                 6.0});
  all.push_back({"star", synthetic::radial_noise(synthetic::star(centre, 0.4, 0.2, 8, 25), centre, 0.008, 5), 60.0});
  return all;
}

void print_row(const char* mesh, const CycleStats& s) {
  std::printf("| %-12s | %8d | %9.3f | %10.3f | %8ld | %9.5f | %7.5f | %6.1f |\n", mesh, s.vertices, s.solve_seconds,
              s.remesh_seconds, s.steps, s.energy, s.min_size, s.min_angle_deg);
}

}  // namespace

int main(int argc, char** argv) {
  // The adaptive loop may refine down to the finest uniform size, so both resolve the curve alike.
  const double finest_h = 0.00625;
  Options options;
  options.min_size_px = 1.0;
  const double pixel = finest_h;
  for (const Case& c : cases()) {
    bool wanted = argc <= 1;
    for (int a = 1; a < argc; ++a) wanted |= (c.name == argv[a]);
    if (!wanted) continue;
    const SignedDistance psi({c.curve});
    std::printf("\n%s, lambda = %g\n\n", c.name.c_str(), c.lambda);
    std::printf("| mesh         | vertices | solve s   | remesh s   | steps    | energy    | min h   | min ang |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    double uniform_total = 0.0;
    CycleStats finest;
    for (double h : {0.05, 0.025, 0.0125, 0.00625}) {
      const LevelSetSolution u = solve_uniform(psi, 1.0, 1.0, h, c.lambda, options);
      char label[32];
      std::snprintf(label, sizeof label, "uniform %g", h);
      print_row(label, u.report.cycles[0]);
      uniform_total = u.report.cycles[0].solve_seconds + u.report.cycles[0].remesh_seconds;
      finest = u.report.cycles[0];
    }
    const LevelSetSolution a = solve_adaptive(psi, 1.0, 1.0, pixel, c.lambda, options);
    double solve = 0.0, remesh = 0.0;
    for (std::size_t k = 0; k < a.report.cycles.size(); ++k) {
      char label[32];
      std::snprintf(label, sizeof label, "adaptive %zu", k + 1);
      print_row(label, a.report.cycles[k]);
      solve += a.report.cycles[k].solve_seconds;
      remesh += a.report.cycles[k].remesh_seconds;
    }
    const CycleStats& last = a.report.cycles.back();
    std::printf("\nadaptive total %.3f s (remesh %.1f %%), finest uniform %.3f s: %.1fx faster; vertices %.2f of uniform; "
                "energy %+.3f %% vs finest uniform\n",
                solve + remesh, 100.0 * remesh / (solve + remesh), uniform_total, uniform_total / (solve + remesh),
                static_cast<double>(last.vertices) / finest.vertices, 100.0 * (last.energy - finest.energy) / finest.energy);
  }
  return 0;
}
