#include "bench/paper/runs.hpp"

#include "bench/paper/experiments.hpp"
#include "level_set/energy.hpp"
#include "level_set/zero_contour.hpp"
#include "solve/solve_cycle.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace curvesmooth::bench {

void reset_peak_memory() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}
double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

namespace {

double curve_energy_of(const LevelSetSolution& s, double lambda) {
  return curve_energy(s.mesh, s.phi, s.psi0, std::vector<double>(s.mesh.vertex_count(), lambda)).total();
}

}  // namespace

MeshRun run_uniform(const SignedDistance& psi, double h, double lambda, const Options& options) {
  MeshRun run;
  run.solution = solve_uniform(psi, 1.0, 1.0, h, lambda, options);
  run.cycles = run.solution.report.cycles;
  run.curve = curve_energy_of(run.solution, lambda);
  return run;
}

MeshRun run_adaptive(const SignedDistance& psi, double lambda, const Options& options) {
  MeshRun run;
  run.solution = solve_adaptive(psi, 1.0, 1.0, kMinSize, lambda, options);
  run.cycles = run.solution.report.cycles;
  run.curve = curve_energy_of(run.solution, lambda);
  return run;
}

MeshRun median_run(const std::function<MeshRun()>& run, int repeats) {
  std::vector<MeshRun> runs;
  for (int k = 0; k < repeats; ++k) runs.push_back(run());
  MeshRun result = runs.back();
  for (std::size_t c = 0; c < result.cycles.size(); ++c) {
    std::vector<double> solve, remesh;
    for (const MeshRun& r : runs)
      if (c < r.cycles.size()) solve.push_back(r.cycles[c].solve_seconds), remesh.push_back(r.cycles[c].remesh_seconds);
    std::sort(solve.begin(), solve.end());
    std::sort(remesh.begin(), remesh.end());
    result.cycles[c].solve_seconds = solve[solve.size() / 2];
    result.cycles[c].remesh_seconds = remesh[remesh.size() / 2];
  }
  return result;
}

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string steps_text(const CycleStats& c) {
  return std::to_string(c.steps) + (c.steady ? "" : " (cap)");
}

double percent(double value, double reference) { return 100.0 * (value - reference) / reference; }

std::vector<Polyline> zero_curves_px(const LevelSetSolution& s, double image_px) {
  return scaled(zero_contour(s.mesh, s.phi), image_px);
}

std::vector<Contour> contours_of(const std::vector<Polyline>& curves_px) {
  std::vector<Contour> out;
  for (const Polyline& ring : curves_px) out.push_back(Contour{to_ring(ring), false, -1});
  return out;
}

}  // namespace curvesmooth::bench
