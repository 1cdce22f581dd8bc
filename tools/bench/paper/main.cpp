// The paper's experiments (SPEC.md section 6, issue 5), with the paper's uniform-grid scheme and three
// simple mask smoothers beside ours, and a gallery.
//
// Per experiment (noisy circle, rectangle, 8-pointed star, triangle, two noisy silhouettes, a real mask):
//  1. Tables in the paper's form: uniform meshes h = 0.05, 0.025, 0.0125 (and 0.00625 as a reference) and every
//     adaptive cycle: vertices, solve s, remesh s, energy E (paper's eq. 1) and curve energy (length +
//     lambda |S symdiff S0|), for our fast scheme and the paper's explicit scheme (dt = 1e-6, re-initialization
//     every 1000 steps, step cap --paper-cap), with the paper's own figures beside ours where it has them.
//  2. The paper's finite-difference scheme (eq. 3) on a uniform node grid (--grid N nodes per side - 1),
//     dt = 0.05 h^2, no re-initialization: steps, seconds, energies, and the mean distance of its zero level
//     set to ours in pixels.
//  3. Peers on the rasterized noisy mask (--image px): blur + threshold, median, open + close, each swept over
//     a small parameter grid, and ours (smooth(), radius swept, and the default), scored by the mean symmetric
//     boundary distance to the clean shape in pixels (synthetic cases only).
//  4. A gallery overlay per experiment in --gallery DIR (input boundary orange-red, ours cyan, the final
//     adaptive mesh faint grey).
// Peak memory per experiment: /proc/self/status VmHWM after resetting it through /proc/self/clear_refs.
// Everything runs on one thread (omp_set_num_threads(1)) and reads only files under samples/.
//
//   bench_paper [--only NAME[,NAME...]] [--gallery DIR] [--grid N] [--image PX] [--paper-cap STEPS]
//               [--grid-cap STEPS] [--repeats N] [--grid-overlay] [--no-paper] [--no-peers] [--no-grid]
//   Defaults: all experiments, gallery in docs/gallery of the source tree, grid 256, image 512, paper cap 60000,
//   grid cap 20000, 3 repeats of the fast runs (median seconds); --gallery '' writes no pictures.
#include "baselines/curve_distance.hpp"
#include "baselines/grid_flow.hpp"
#include "baselines/mask_filters.hpp"
#include "bench/paper/experiments.hpp"
#include "bench/paper/gallery.hpp"
#include "bench/paper/runs.hpp"
#include "front/mask_boundary.hpp"
#include "level_set/energy.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/flow.hpp"
#include "level_set/zero_contour.hpp"
#include "seconds_since.hpp"

#include <curvesmooth/render.hpp>
#include <curvesmooth/smooth.hpp>

#include <CLI/CLI.hpp>
#include <omp.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace curvesmooth;
using namespace curvesmooth::bench;

namespace {

struct Settings {
  std::vector<std::string> only;
  std::string gallery = std::string(CURVESMOOTH_SOURCE_DIR) + "/docs/gallery";
  int grid = 256;
  int image = 512;
  long paper_cap = 60000;
  long grid_cap = 20000;
  int repeats = 3;            // timed runs of the fast scheme; medians are printed
  bool grid_overlay = false;  // also write NAME_grid.png: the grid scheme's zero level set (orange) against ours (cyan)
  bool paper = true, peers = true, grid_flow = true;
};

struct Summary {
  std::string name;
  int finest_vertices = 0, adaptive_vertices = 0;
  double finest_energy = 0, adaptive_energy = 0, finest_curve = 0, adaptive_curve = 0;
  double finest_seconds = 0, adaptive_seconds = 0, remesh_share = 0, paper_remesh_share = 0;
  int reference_vertices = 0;  // uniform 0.00625: the adaptive floor everywhere
  double reference_energy = 0, reference_curve = 0, reference_seconds = 0;
  double fast_over_paper_uniform = 0, fast_over_paper_adaptive = 0, paper_curve_diff = 0;
  double memory_mb = 0;
  bool paper_capped = false;
};

// The runs of one experiment: uniform meshes with both schemes, and the adaptive loop.
struct Runs {
  std::vector<double> sizes{0.05, 0.025, 0.0125, 0.00625};
  std::vector<MeshRun> uniform_fast, uniform_paper;  // the paper's scheme on the three coarser sizes only
  MeshRun adaptive_fast;
  std::optional<MeshRun> adaptive_paper;
};

Runs solve_runs(const Experiment& e, const SignedDistance& psi, const Settings& settings) {
  Options fast;
  fast.min_size_px = 1.0;  // with pixel = kMinSize: the adaptive floor is kMinSize
  Options paper = fast;
  paper.scheme = Scheme::Paper;
  paper.max_steps = settings.paper_cap;
  Runs runs;
  for (double h : runs.sizes) {
    runs.uniform_fast.push_back(median_run([&] { return run_uniform(psi, h, e.lambda, fast); }, settings.repeats));
    if (settings.paper && h > 0.01) runs.uniform_paper.push_back(run_uniform(psi, h, e.lambda, paper));
  }
  runs.adaptive_fast = median_run([&] { return run_adaptive(psi, e.lambda, fast); }, settings.repeats);
  if (settings.paper) runs.adaptive_paper = run_adaptive(psi, e.lambda, paper);
  return runs;
}

// The table in the paper's form: every uniform mesh and adaptive cycle, both schemes, the paper's figures.
void print_paper_table(const Experiment& e, const Runs& runs, const Settings& settings) {
  const std::vector<double>& sizes = runs.sizes;
  const std::vector<MeshRun>& uniform_fast = runs.uniform_fast;
  const std::vector<MeshRun>& uniform_paper = runs.uniform_paper;
  const MeshRun& adaptive_fast = runs.adaptive_fast;
  const std::optional<MeshRun>& adaptive_paper = runs.adaptive_paper;
  std::printf("\nfast = primal-dual (Scheme::Fast); paper = explicit dt = 1e-6, re-init every 1000 steps, cap %ld steps "
              "(Scheme::Paper); 2009 = the paper's own figures (side-2 domain: 4x our vertices at equal h, other "
              "energy scale)\n\n",
              settings.paper_cap);
  std::printf("| mesh | vertices | fast steps | fast solve s | remesh s | fast E | fast curve E | paper vertices | paper steps | "
              "paper solve s | paper E | paper curve E | 2009 nodes | 2009 CPU s | 2009 E |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  auto paper_cells = [](const std::optional<PaperRow>& row) {
    if (!row) return std::string("| | | |");
    return "| " + std::to_string(row->nodes) + " | " + fmt("%.2f", row->seconds) + " | " + fmt("%.3f", row->energy) + " |";
  };
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const CycleStats& f = uniform_fast[k].cycles[0];
    std::printf("| uniform %g | %d | %ld | %.3f | %.3f | %.5f | %.5f ", sizes[k], f.vertices, f.steps, f.solve_seconds,
                f.remesh_seconds, f.energy, uniform_fast[k].curve);
    if (k < uniform_paper.size()) {
      const CycleStats& p = uniform_paper[k].cycles[0];
      std::printf("| %d | %s | %.3f | %.5f | %.5f ", p.vertices, steps_text(p).c_str(), p.solve_seconds, p.energy,
                  uniform_paper[k].curve);
    } else {
      std::printf("| | | | | ");
    }
    std::optional<PaperRow> row;
    if (e.paper && k < e.paper->uniform.size()) row = e.paper->uniform[k];
    std::printf("%s\n", paper_cells(row).c_str());
  }
  const std::size_t cycles = std::max(adaptive_fast.cycles.size(), adaptive_paper ? adaptive_paper->cycles.size() : 0);
  for (std::size_t k = 0; k < cycles; ++k) {
    std::printf("| adaptive %zu ", k + 1);
    if (k < adaptive_fast.cycles.size()) {
      const CycleStats& f = adaptive_fast.cycles[k];
      const std::string curve = k + 1 == adaptive_fast.cycles.size() ? fmt("%.5f", adaptive_fast.curve) : "";
      std::printf("| %d | %ld | %.3f | %.3f | %.5f | %s ", f.vertices, f.steps, f.solve_seconds, f.remesh_seconds, f.energy,
                  curve.c_str());
    } else {
      std::printf("| | | | | | ");
    }
    if (adaptive_paper && k < adaptive_paper->cycles.size()) {
      const CycleStats& p = adaptive_paper->cycles[k];
      const std::string curve = k + 1 == adaptive_paper->cycles.size() ? fmt("%.5f", adaptive_paper->curve) : "";
      std::printf("| %d | %s | %.3f | %.5f | %s ", p.vertices, steps_text(p).c_str(), p.solve_seconds, p.energy,
                  curve.c_str());
    } else {
      std::printf("| | | | | ");
    }
    std::optional<PaperRow> row;
    if (e.paper && k < e.paper->adaptive.size()) row = e.paper->adaptive[k];
    std::printf("%s\n", paper_cells(row).c_str());
  }
}

// The paper's claims on this experiment: adaptive against the finest uniform mesh, fast against the paper's scheme.
void print_claims(const Runs& runs, const Settings& settings, Summary& summary) {
  const std::vector<MeshRun>& uniform_fast = runs.uniform_fast;
  const std::vector<MeshRun>& uniform_paper = runs.uniform_paper;
  const MeshRun& adaptive_fast = runs.adaptive_fast;
  const std::optional<MeshRun>& adaptive_paper = runs.adaptive_paper;
  const CycleStats& finest = uniform_fast[2].cycles[0];  // h = 0.0125, the paper's finest uniform mesh
  const CycleStats& last = adaptive_fast.cycles.back();
  summary.finest_vertices = finest.vertices;
  summary.adaptive_vertices = last.vertices;
  summary.finest_energy = finest.energy;
  summary.adaptive_energy = last.energy;
  summary.finest_curve = uniform_fast[2].curve;
  summary.adaptive_curve = adaptive_fast.curve;
  summary.finest_seconds = finest.solve_seconds + finest.remesh_seconds;
  summary.adaptive_seconds = adaptive_fast.total_seconds();
  const CycleStats& reference = uniform_fast[3].cycles[0];
  summary.reference_vertices = reference.vertices;
  summary.reference_energy = reference.energy;
  summary.reference_curve = uniform_fast[3].curve;
  summary.reference_seconds = reference.solve_seconds + reference.remesh_seconds;
  double remesh = 0.0;
  for (const CycleStats& c : adaptive_fast.cycles) remesh += c.remesh_seconds;
  summary.remesh_share = remesh / summary.adaptive_seconds;
  std::printf("\nadaptive (fast) vs uniform 0.0125 (fast): E %+.3f %%, curve E %+.3f %%, vertices %.2f, time %.3f s vs "
              "%.3f s (%.1fx), remesh %.1f %% of the adaptive total; vs uniform 0.00625: E %+.3f %%, curve E %+.3f %%\n",
              percent(last.energy, finest.energy), percent(adaptive_fast.curve, uniform_fast[2].curve),
              static_cast<double>(last.vertices) / finest.vertices, summary.adaptive_seconds, summary.finest_seconds,
              summary.finest_seconds / summary.adaptive_seconds, 100.0 * summary.remesh_share,
              percent(last.energy, uniform_fast[3].cycles[0].energy),
              percent(adaptive_fast.curve, uniform_fast[3].curve));
  if (settings.paper) {
    const CycleStats& p = uniform_paper[2].cycles[0];
    summary.fast_over_paper_uniform = p.solve_seconds / finest.solve_seconds;
    double paper_solve = 0.0, fast_solve = 0.0;
    double paper_remesh = 0.0;
    for (const CycleStats& c : adaptive_paper->cycles) {
      paper_solve += c.solve_seconds;
      paper_remesh += c.remesh_seconds;
      summary.paper_capped |= !c.steady;
    }
    summary.paper_remesh_share = paper_remesh / (paper_solve + paper_remesh);
    for (const CycleStats& c : adaptive_fast.cycles) fast_solve += c.solve_seconds;
    for (const MeshRun& r : uniform_paper) summary.paper_capped |= !r.cycles[0].steady;
    summary.fast_over_paper_adaptive = paper_solve / fast_solve;
    summary.paper_curve_diff = percent(adaptive_fast.curve, adaptive_paper->curve);
    std::printf("fast vs paper scheme: uniform 0.0125 solve %.1fx faster (curve E %+.3f %%); adaptive solves %.1fx "
                "faster (curve E %+.3f %%); paper-scheme adaptive run: remesh %.1f %% of its total%s\n",
                summary.fast_over_paper_uniform, percent(uniform_fast[2].curve, uniform_paper[2].curve),
                summary.fast_over_paper_adaptive, summary.paper_curve_diff, 100.0 * summary.paper_remesh_share,
                summary.paper_capped ? "; some paper-scheme solves hit the step cap" : "");
  }
}

// The paper's finite-difference scheme (eq. 3) on a uniform node grid, against our adaptive result.
void print_grid_scheme(const Experiment& e, const SignedDistance& psi, const Runs& runs, const Settings& settings,
                       const Summary& summary) {
  const double image_px = std::max(e.mask.cols, e.mask.rows);
  const MeshRun& adaptive_fast = runs.adaptive_fast;
  const CycleStats& last = adaptive_fast.cycles.back();
  if (settings.grid_flow) {
    baselines::Grid grid{settings.grid, settings.grid, 1.0 / settings.grid};
    const std::vector<double> psi0 = psi.evaluate(baselines::grid_points(grid));
    std::vector<double> phi = psi0;
    baselines::GridFlowSettings grid_settings;
    grid_settings.max_steps = settings.grid_cap;
    // The pseudo-time window of Scheme::Paper's test (its window rounded up to whole re-initialization periods of
    // 1000 steps of 1e-6), so that both explicit schemes are called steady on the same terms.
    grid_settings.window = std::ceil(steady_window(e.lambda, 1e-6) / 1e-3 - 1e-9) * 1e-3;
    const baselines::GridFlowResult r = baselines::solve_grid_flow(grid, psi0, e.lambda, phi, grid_settings);
    const FlatMesh mesh = baselines::grid_flat_mesh(grid);
    const std::vector<double> lambda(mesh.vertex_count(), e.lambda);
    const double E = energy(mesh, phi, psi0, lambda).total();
    const double curve = curve_energy(mesh, phi, psi0, lambda).total();
    const baselines::CurveDistance d = baselines::curve_distance(scaled(zero_contour(mesh, phi), image_px),
                                                                 zero_curves_px(adaptive_fast.solution, image_px), 0.25);
    std::printf("\nFD grid scheme (paper eq. 3) on %d x %d nodes (h = %.5f = %.2f px), dt = 0.05 h^2 = %.3g, no re-init: "
                "%ld steps%s, %.2f s (%.1fx our adaptive total), E %.5f (%+.3f %% vs adaptive), curve E %.5f (%+.3f %%), "
                "zero level set vs ours: mean %.2f px, Hausdorff %.2f px\n",
                grid.nx + 1, grid.ny + 1, grid.h, grid.h * image_px, r.dt, r.steps, r.steady ? "" : " (cap)", r.seconds,
                r.seconds / summary.adaptive_seconds, E, percent(E, last.energy), curve, percent(curve, adaptive_fast.curve),
                d.mean, d.hausdorff);
    if (settings.grid_overlay && !settings.gallery.empty()) {
      cv::Mat grey = e.mask * 0.4;
      const cv::Mat overlay = draw_overlay(grey, contours_of(scaled(zero_contour(mesh, phi), image_px)),
                                           contours_of(zero_curves_px(adaptive_fast.solution, image_px)));
      cv::imwrite(settings.gallery + "/" + e.name + "_grid.png", overlay);
    }
  }
}

// The peers on the rasterized noisy mask, and ours through the public API, against the clean shape.
void print_peers(const Experiment& e, const Settings& settings) {
  const double image_px = std::max(e.mask.cols, e.mask.rows);
  if (settings.peers && !e.clean.empty()) {
    const std::vector<Polyline> clean_px = scaled(e.clean, image_px);
    auto score = [&](const cv::Mat& result) {
      return baselines::curve_distance(mask_boundary(result), clean_px, 0.25).mean;
    };
    struct Best {
      std::string parameter;
      double distance = std::numeric_limits<double>::infinity();
    };
    auto sweep = [&](const char* unit, const std::vector<double>& values, const std::function<cv::Mat(double)>& method) {
      Best best;
      std::string all;
      for (double v : values) {
        const double d = score(method(v));
        all += fmt("%g", v) + ":" + fmt("%.2f", d) + " ";
        if (d < best.distance) best = {fmt("%g", v) + unit, d};
      }
      return std::make_pair(best, all);
    };
    std::printf("\npeers on the %d px noisy mask: mean symmetric boundary distance to the clean shape (px), "
                "parameter:distance for each value swept\n\n| method | best parameter | distance px | sweep |\n|---|---|---|---|\n",
                static_cast<int>(image_px));
    std::printf("| input mask (nothing done) | | %.2f | |\n", score(e.mask));
    const auto blur = sweep(" px sigma", {1, 2, 3, 4, 6, 8, 12, 16},
                            [&](double v) { return baselines::blur_threshold(e.mask, v); });
    std::printf("| Gaussian blur + threshold 0.5 | %s | %.2f | %s|\n", blur.first.parameter.c_str(), blur.first.distance,
                blur.second.c_str());
    const auto median = sweep(" px window", {3, 5, 9, 13, 17, 25, 33, 49},
                              [&](double v) { return baselines::median_filter(e.mask, static_cast<int>(v)); });
    std::printf("| median filter | %s | %.2f | %s|\n", median.first.parameter.c_str(), median.first.distance,
                median.second.c_str());
    const auto morph = sweep(" px disk radius", {1, 2, 3, 4, 6, 8, 12, 16},
                             [&](double v) { return baselines::open_close(e.mask, static_cast<int>(v)); });
    std::printf("| opening then closing | %s | %.2f | %s|\n", morph.first.parameter.c_str(), morph.first.distance,
                morph.second.c_str());
    // Ours through the public API, as a user would call it; scored on its mask (pixel edges, like the peers)
    // and on its sub-pixel contours.
    Best best_mask, best_contour;
    std::string all;
    double default_mask = 0, default_contour = 0;
    for (double radius : {2.0, 4.0, 8.0, 16.0, 32.0, 64.0}) {
      Options options;
      options.radius_px = radius;
      const Result result = smooth(e.mask, options);
      const double dm = score(result.mask);
      const std::vector<Polyline> contour_px = contour_polylines(result.contours);
      const double dc = baselines::curve_distance(contour_px, clean_px, 0.25).mean;
      all += fmt("%g", radius) + ":" + fmt("%.2f", dm) + "/" + fmt("%.2f", dc) + " ";
      if (dm < best_mask.distance) best_mask = {fmt("%g px radius", radius), dm};
      if (dc < best_contour.distance) best_contour = {fmt("%g px radius", radius), dc};
    }
    {  // the defaults
      const Result result = smooth(e.mask, Options{});
      default_mask = score(result.mask);
      default_contour = baselines::curve_distance(contour_polylines(result.contours), clean_px, 0.25).mean;
    }
    std::printf("| ours, mask (pixel edges) | %s | %.2f | radius:mask/contour %s|\n", best_mask.parameter.c_str(),
                best_mask.distance, all.c_str());
    std::printf("| ours, sub-pixel contour | %s | %.2f | |\n", best_contour.parameter.c_str(), best_contour.distance);
    std::printf("| ours, default (radius read from the mask), mask / contour | | %.2f / %.2f | |\n", default_mask,
                default_contour);
  }
}

Summary run_experiment(const Experiment& e, const Settings& settings) {
  reset_peak_memory();
  Summary summary;
  summary.name = e.name;
  std::printf("\n## %s\n\n%s\n", e.name.c_str(), e.description.c_str());
  if (!e.clean.empty()) {
    const double per = total_length(e.clean), area = total_area(e.clean);
    std::printf("clean shape: perimeter %.4f, area %.4f, lambda * area %.4f (kept rather than removed needs about "
                "Per < lambda * area: %s)\n",
                per, area, e.lambda * area, per < e.lambda * area ? "yes" : "NO");
  }
  const SignedDistance psi(e.noisy);
  const Runs runs = solve_runs(e, psi, settings);
  print_paper_table(e, runs, settings);
  print_claims(runs, settings, summary);
  print_grid_scheme(e, psi, runs, settings, summary);
  print_peers(e, settings);
  if (!settings.gallery.empty()) write_gallery(e, runs.adaptive_fast.solution, settings.gallery);
  summary.memory_mb = peak_memory_mb();
  std::printf("\npeak memory of this experiment (VmHWM): %.1f MB\n", summary.memory_mb);
  return summary;
}

}  // namespace

int main(int argc, char** argv) {
  omp_set_num_threads(1);  // one core: the paper's timings are single-threaded, and so are these
  Settings settings;
  std::string only;
  CLI::App app{"The paper's experiments with the paper's schemes and simple peers beside ours (issue 5)"};
  app.add_option("--only", only, "experiments NAME[,NAME...] (circle, rectangle, star, triangle, horse, head, bbbc039)");
  app.add_option("--gallery", settings.gallery, "folder of the gallery overlays; '' writes none");
  app.add_option("--grid", settings.grid, "the grid scheme's nodes per side - 1")->check(CLI::Range(2, 4096));
  app.add_option("--image", settings.image, "the peers' mask size, px")->check(CLI::Range(16, 8192));
  app.add_option("--paper-cap", settings.paper_cap, "step cap of the paper's explicit scheme")->check(CLI::PositiveNumber);
  app.add_option("--grid-cap", settings.grid_cap, "step cap of the grid scheme")->check(CLI::PositiveNumber);
  app.add_option("--repeats", settings.repeats, "timed runs of the fast scheme (medians)")->check(CLI::Range(1, 100));
  app.add_flag("--grid-overlay", settings.grid_overlay, "also write NAME_grid.png (the grid scheme against ours)");
  bool no_paper = false, no_peers = false, no_grid = false;
  app.add_flag("--no-paper", no_paper, "leave the paper's explicit scheme out");
  app.add_flag("--no-peers", no_peers, "leave the peers out");
  app.add_flag("--no-grid", no_grid, "leave the grid scheme out");
  CLI11_PARSE(app, argc, argv);
  std::stringstream list(only);
  for (std::string item; std::getline(list, item, ',');) settings.only.push_back(item);
  settings.paper = !no_paper, settings.peers = !no_peers, settings.grid_flow = !no_grid;
  const auto start = std::chrono::steady_clock::now();
  std::vector<Summary> summaries;
  for (const Experiment& e : experiments(settings.image)) {
    if (!settings.only.empty() && std::find(settings.only.begin(), settings.only.end(), e.name) == settings.only.end())
      continue;
    summaries.push_back(run_experiment(e, settings));
    std::fflush(stdout);
  }
  std::printf("\n## summary (fast scheme; finest = uniform h = 0.0125)\n\n| experiment | vertices adaptive / finest | E "
              "adaptive vs finest | curve E adaptive vs finest | time adaptive / finest s | speed-up | remesh share | fast "
              "vs paper, uniform 0.0125 | fast vs paper, adaptive | curve E fast vs paper (adaptive) | peak MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Summary& s : summaries)
    std::printf("| %s | %d / %d = %.2f | %+.3f %% | %+.3f %% | %.3f / %.3f | %.1fx | %.1f %% | %.1fx | %.1fx%s | %+.3f %% | "
                "%.0f |\n",
                s.name.c_str(), s.adaptive_vertices, s.finest_vertices,
                static_cast<double>(s.adaptive_vertices) / s.finest_vertices, percent(s.adaptive_energy, s.finest_energy),
                percent(s.adaptive_curve, s.finest_curve), s.adaptive_seconds, s.finest_seconds,
                s.finest_seconds / s.adaptive_seconds, 100.0 * s.remesh_share, s.fast_over_paper_uniform,
                s.fast_over_paper_adaptive, s.paper_capped ? " (cap)" : "", s.paper_curve_diff, s.memory_mb);
  std::printf("\n## summary against uniform h = 0.00625 (the adaptive floor; fast scheme)\n\n| experiment | vertices "
              "adaptive / uniform | E adaptive vs uniform | curve E adaptive vs uniform | time adaptive / uniform s | "
              "speed-up | paper-scheme adaptive: remesh share |\n|---|---|---|---|---|---|---|\n");
  for (const Summary& s : summaries)
    std::printf("| %s | %d / %d = %.2f | %+.3f %% | %+.3f %% | %.3f / %.3f | %.1fx | %.1f %% |\n", s.name.c_str(),
                s.adaptive_vertices, s.reference_vertices, static_cast<double>(s.adaptive_vertices) / s.reference_vertices,
                percent(s.adaptive_energy, s.reference_energy), percent(s.adaptive_curve, s.reference_curve),
                s.adaptive_seconds, s.reference_seconds, s.reference_seconds / s.adaptive_seconds,
                100.0 * s.paper_remesh_share);
  std::printf("\nbench total %.1f s\n", seconds_since(start));
  return 0;
}
