#pragma once
// One timed run of the level-set solver on the paper's unit square (uniform or adaptive), with the curve
// energy at its end; peak memory; the formatting helpers of the tables.
#include "solve/level_set_solver.hpp"

#include <curvesmooth/geometry.hpp>
#include <curvesmooth/options.hpp>
#include <curvesmooth/smooth.hpp>

#include <functional>
#include <string>
#include <vector>

namespace curvesmooth::bench {

/// Peak memory of the current experiment: reset the high-water mark, read it back (Linux >= 4.0).
void reset_peak_memory();
double peak_memory_mb();

struct MeshRun {
  std::vector<CycleStats> cycles;
  double curve = 0.0;  // curve energy at the end
  LevelSetSolution solution;
  double total_seconds() const {
    double t = 0.0;
    for (const CycleStats& c : cycles) t += c.solve_seconds + c.remesh_seconds;
    return t;
  }
};

MeshRun run_uniform(const SignedDistance& psi, double h, double lambda, const Options& options);
MeshRun run_adaptive(const SignedDistance& psi, double lambda, const Options& options);

/// Runs `run` `repeats` times and keeps the last run with every cycle's solve and remesh seconds replaced by
/// the median over the runs (the runs are deterministic: same meshes, steps and energies).
MeshRun median_run(const std::function<MeshRun()>& run, int repeats);

std::string fmt(const char* format, double value);
std::string steps_text(const CycleStats& c);
double percent(double value, double reference);

/// phi's zero level set in pixels of an image_px image.
std::vector<Polyline> zero_curves_px(const LevelSetSolution& s, double image_px);
/// Rings as public Contours (for draw_overlay).
std::vector<Contour> contours_of(const std::vector<Polyline>& curves_px);

}  // namespace curvesmooth::bench
