// Does the adaptive run reach the minimizer? The paper's model on a noisy circle mask (lambda 20, 512 px,
// min size 0.5 px): the adaptive loop against one uniform mesh at the adaptive run's finest size, both
// solved by the product's solver to its duality-gap rule. Compared on the curve energy
// Per(S) + lambda |S symdiff S0| (the zero level set alone, cut exactly from the P1 functions), which
// every correct solver on a fine enough mesh brings to the same minimum (SPEC.md section 2).
// Usage: bench_convergence [--tol T] [--size PX] [--no-uniform]
#include "front/mask_boundary.hpp"
#include "level_set/energy.hpp"
#include "level_set/signed_distance.hpp"
#include "solve/solve_cycle.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace curvesmooth;

namespace {

// The noisy circle as the product sees it: a size x size mask (pixel centres inside the polyline, even-odd),
// whose crack-edge boundary is scaled to normalized units.
std::vector<Polyline> noisy_circle_mask_boundary(int size) {
  const Vec2 centre{0.5, 0.5};
  const Polyline curve = synthetic::radial_noise(synthetic::circle(centre, 0.3, 400), centre, 0.01, 7);
  const EvenOddRule rule({curve});
  cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c)
      if (rule.inside({(c + 0.5) / size, (r + 0.5) / size})) mask.at<unsigned char>(r, c) = 255;
  return scaled(mask_boundary(mask), 1.0 / size);
}

double curve_energy_of(const LevelSetSolution& s, double lambda) {
  const std::vector<double> field(s.mesh.vertex_count(), lambda);
  return curve_energy(s.mesh, s.phi, s.psi0, field).total();
}

double seconds_of(const SmoothReport& report) {
  double total = 0.0;
  for (const CycleStats& c : report.cycles) total += c.solve_seconds + c.remesh_seconds;
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  double tol = Options{}.gap_tol;
  int size = 512;
  bool uniform = true;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--tol") && a + 1 < argc) tol = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--size") && a + 1 < argc) size = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--no-uniform")) uniform = false;
  }
  const double lambda = 20.0, pixel = 1.0 / size;
  const SignedDistance psi(noisy_circle_mask_boundary(size));
  Options options;
  options.model = Model::Paper;
  options.gap_tol = tol;
  options.min_size_px = 1.0;  // what the automatic size is for this model (Model::Paper): printed as a number
  std::printf("noisy circle, lambda %g, %d px, min size %g px, gap tol %g\n\n", lambda, size, options.min_size_px, tol);
  std::printf("| run | cycle | vertices | steps | gap | E (paper) | curve energy | seconds |\n|---|---|---|---|---|---|---|---|\n");
  const LevelSetSolution adaptive = solve_adaptive(psi, 1.0, 1.0, pixel, lambda, options);
  for (std::size_t k = 0; k < adaptive.report.cycles.size(); ++k) {
    const CycleStats& c = adaptive.report.cycles[k];
    std::printf("| adaptive | %zu | %d | %ld | %.1e | %.5f | | %.3f |\n", k + 1, c.vertices, c.steps, c.gap, c.energy,
                c.solve_seconds + c.remesh_seconds);
  }
  const double adaptive_curve = curve_energy_of(adaptive, lambda);
  const double adaptive_seconds = seconds_of(adaptive.report);
  const double finest = adaptive.report.cycles.back().min_size;
  std::printf("| adaptive | total | %d | | | %.5f | %.5f | %.3f |\n", adaptive.report.vertices, adaptive.report.energy,
              adaptive_curve, adaptive_seconds);
  if (!uniform) return 0;
  const LevelSetSolution reference = solve_uniform(psi, 1.0, 1.0, finest, lambda, options);
  const CycleStats& u = reference.report.cycles[0];
  const double reference_curve = curve_energy_of(reference, lambda);
  const double reference_seconds = seconds_of(reference.report);
  std::printf("| uniform h = %.2f px | 1 | %d | %ld | %.1e | %.5f | %.5f | %.3f |\n", finest / pixel, u.vertices, u.steps,
              u.gap, u.energy, reference_curve, reference_seconds);
  std::printf("\nadaptive curve energy %+.3f %% of uniform; vertices %.3f of uniform; %.1fx faster\n",
              100.0 * (adaptive_curve - reference_curve) / reference_curve,
              static_cast<double>(adaptive.report.vertices) / u.vertices, reference_seconds / adaptive_seconds);
  return 0;
}
