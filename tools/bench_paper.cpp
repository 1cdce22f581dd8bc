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
#include "front/mask_boundary.hpp"
#include "level_set/energy.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/zero_contour.hpp"
#include "solve/solve_cycle.hpp"
#include "synthetic/noisy_shapes.hpp"
#include "seconds_since.hpp"

#include <curvesmooth/render.hpp>
#include <curvesmooth/smooth.hpp>
#include <curvesmooth/threshold.hpp>

#include <omp.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

constexpr double kMinSize = 0.00625;  // adaptive floor: half the finest uniform size of the paper's tables

// ---------------------------------------------------------------------------------------------------
// The paper's figures (SPEC.md section 6): side-2 domain, 2009 hardware, CPU s = solver iterations only.
struct PaperRow {
  int nodes;
  double seconds;
  double energy;
};
struct PaperFigures {
  std::vector<std::optional<PaperRow>> uniform;  // h = 0.05, 0.025, 0.0125
  std::vector<PaperRow> adaptive;                // per cycle
};

PaperFigures paper_circle() {
  return {{PaperRow{1919, 2.33, 4.267}, PaperRow{7462, 7.64, 4.17}, PaperRow{29566, 76.45, 4.15}},
          {{503, 2.38, 4.267}, {1335, 4.70, 4.201}, {3026, 7.97, 4.155}, {5293, 28.45, 4.142}}};
}
PaperFigures paper_rectangle() {
  return {{PaperRow{1919, 3.00, 5.923}, PaperRow{7462, 6.12, 5.834}, PaperRow{29566, 123.55, 5.796}},
          {{1351, 3.72, 5.78}, {2296, 5.96, 5.76}, {4554, 20.72, 5.74}}};
}
PaperFigures paper_star() {
  return {{std::nullopt, std::nullopt, std::nullopt},
          {{503, 0.985, 7.026}, {1236, 2.03, 6.917}, {3386, 4.16, 6.897}, {8271, 14.16, 6.599}}};
}

// ---------------------------------------------------------------------------------------------------
struct Experiment {
  std::string name;              // gallery file stem
  std::string description;
  std::vector<Polyline> noisy;   // the input curves, normalized units in [0, 1]^2
  std::vector<Polyline> clean;   // the clean shape (empty: unknown)
  double lambda = 0.0;
  std::optional<PaperFigures> paper;
  cv::Mat mask;                  // the input as a mask for the peers and the gallery
  int gallery_scale = 1;
};

// Pixel (c, r) is foreground when its centre is inside the curves (even-odd rule), as rasterize() does.
cv::Mat rasterize_curves(const std::vector<Polyline>& curves, int size) {
  const EvenOddRule rule(curves);
  cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c)
      if (rule.inside({(c + 0.5) / size, (r + 0.5) / size})) mask.at<std::uint8_t>(r, c) = 255;
  return mask;
}

double total_area(const std::vector<Polyline>& curves) {
  double area = 0.0;
  for (const Polyline& ring : curves)
    for (std::size_t k = 0; k < ring.size(); ++k) area += cross(ring[k], ring[(k + 1) % ring.size()]);
  return std::abs(0.5 * area);  // one outer ring per shape here
}

// The paper's noise, moved along the curve's normal instead of the ray from a centre: each point by a uniform
// amount in [-amplitude, amplitude], fixed seed. On a shape that is not star-shaped (a horse's tail and legs run
// nearly radially from its centre) radial moves slide points along the curve, where they are no noise at all and
// can fold it; along the normal the noise is the same everywhere. The slits inside the horse's tail and a leg
// are in the sample itself.
Polyline normal_noise(const Polyline& clean, double amplitude, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Polyline ring;
  const std::size_t n = clean.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 tangent = clean[(k + 1) % n] - clean[(k + n - 1) % n];
    const double length = norm(tangent);
    const Vec2 normal = length > 0 ? Vec2{-tangent.y / length, tangent.x / length} : Vec2{0, 0};
    ring.push_back(clean[k] + noise(random) * normal);
  }
  return ring;
}

// A silhouette from a mask file: its pixel-edge boundary resampled every `spacing_px` source pixels, mapped
// so that its bounding box is centred in [0, 1]^2 with the longer side `extent`, then perturbed along the
// normal by uniform amounts in [-amplitude, amplitude] (normalized).
void silhouette(Experiment& e, const cv::Mat& mask, double spacing_px, double extent, double amplitude,
                std::uint32_t seed, int image_px) {
  const std::vector<Polyline> rings = mask_boundary(mask);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Polyline& ring : rings)
    for (const Vec2& p : ring) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double s = extent / std::max(x1 - x0, y1 - y0);
  const Vec2 box_centre{0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  const Vec2 centre{0.5, 0.5};
  for (std::size_t k = 0; k < rings.size(); ++k) {
    Polyline ring;
    for (const Vec2& p : baselines::sample_curves({rings[k]}, spacing_px)) ring.push_back(centre + s * (p - box_centre));
    e.clean.push_back(ring);
    e.noisy.push_back(normal_noise(ring, amplitude, seed + static_cast<std::uint32_t>(k)));
  }
  e.mask = rasterize_curves(e.noisy, image_px);
}

cv::Mat read_mask(const std::string& path) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    std::fprintf(stderr, "bench_paper: cannot read %s\n", path.c_str());
    std::exit(2);
  }
  return threshold_image(image);
}

std::vector<Experiment> experiments(int image_px) {
  const std::string samples = std::string(CURVESMOOTH_SOURCE_DIR) + "/samples/";
  const Vec2 centre{0.5, 0.5};
  std::vector<Experiment> all;
  auto synthetic_case = [&](std::string name, std::string description, Polyline clean, double amplitude,
                            std::uint32_t seed, double lambda, std::optional<PaperFigures> paper) {
    Experiment e;
    e.name = std::move(name);
    e.description = std::move(description);
    e.clean = {clean};
    e.noisy = {synthetic::radial_noise(clean, centre, amplitude, seed)};
    e.lambda = lambda;
    e.paper = std::move(paper);
    e.mask = rasterize_curves(e.noisy, image_px);
    all.push_back(std::move(e));
  };
  // The same inputs as tools/bench_adaptive.cpp. The paper's lambdas are for a domain of side 2; ours has
  // side 1, so they double (SPEC.md section 6).
  synthetic_case("circle", "noisy circle r = 0.3, 400 points, radial noise 0.01, seed 7, lambda 20",
                 synthetic::circle(centre, 0.3, 400), 0.01, 7, 20.0, paper_circle());
  synthetic_case("rectangle", "noisy rectangle 0.8 x 0.6, 400 points, radial noise 0.01, seed 11, lambda 6 (paper 3)",
                 synthetic::polygon({{0.1, 0.2}, {0.9, 0.2}, {0.9, 0.8}, {0.1, 0.8}}, 100), 0.01, 11, 6.0,
                 paper_rectangle());
  synthetic_case("star", "noisy 8-pointed star r = 0.4 / 0.2, 400 points, radial noise 0.008, seed 5, lambda 60 (paper 30)",
                 synthetic::star(centre, 0.4, 0.2, 8, 25), 0.008, 5, 60.0, paper_star());
  {
    std::vector<Vec2> corners;
    for (int k = 0; k < 3; ++k) {
      const double angle = -M_PI / 2 + 2 * M_PI * k / 3;
      corners.push_back({0.5 + 0.4 * std::cos(angle), 0.55 + 0.4 * std::sin(angle)});
    }
    synthetic_case("triangle", "noisy equilateral triangle, circumradius 0.4, 300 points, radial noise 0.01, seed 3, lambda 20",
                   synthetic::polygon(corners, 100), 0.01, 3, 20.0, std::nullopt);
  }
  {
    Experiment e;
    e.name = "horse";
    e.description = "samples/skimage_horse.png boundary, 80 % of the square, resampled every 2 source px, noise along the "
                    "normal 0.004, seed 21, lambda 120";
    silhouette(e, read_mask(samples + "skimage_horse.png"), 2.0, 0.8, 0.004, 21, image_px);
    e.lambda = 120.0;
    all.push_back(std::move(e));
  }
  {
    Experiment e;
    e.name = "head";
    e.description = "samples/opencv_pic1.png, the head silhouette (Otsu, inverted, the component at (45, 230)), 80 % of "
                    "the square, resampled every 1 source px, noise along the normal 0.004, seed 23, lambda 120";
    ThresholdOptions threshold;
    threshold.invert = true;  // dark shapes on white
    const cv::Mat objects = threshold_image(cv::imread(samples + "opencv_pic1.png", cv::IMREAD_UNCHANGED), threshold);
    cv::Mat labels;
    cv::connectedComponents(objects, labels, 8);
    const int head = labels.at<int>(230, 45);
    cv::Mat component;
    cv::compare(labels, head, component, cv::CMP_EQ);
    silhouette(e, component, 1.0, 0.8, 0.004, 23, image_px);
    e.lambda = 120.0;
    all.push_back(std::move(e));
  }
  {
    Experiment e;
    e.name = "bbbc039";
    e.description = "samples/bbbc039_crop.png (232 x 232 nuclei mask) as it is, lambda 116 (radius 4 px)";
    e.mask = read_mask(samples + "bbbc039_crop.png");
    e.noisy = scaled(mask_boundary(e.mask), 1.0 / std::max(e.mask.cols, e.mask.rows));
    e.lambda = 2.0 / (4.0 / std::max(e.mask.cols, e.mask.rows));
    e.gallery_scale = 2;
    all.push_back(std::move(e));
  }
  return all;
}

// ---------------------------------------------------------------------------------------------------
// Peak memory of the current experiment: reset the high-water mark, read it back (Linux >= 4.0).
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

double curve_energy_of(const LevelSetSolution& s, double lambda) {
  return curve_energy(s.mesh, s.phi, s.psi0, std::vector<double>(s.mesh.vertex_count(), lambda)).total();
}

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

// Runs `run` `repeats` times and keeps the last run with every cycle's solve and remesh seconds replaced by
// the median over the runs (the runs are deterministic: same meshes, steps and energies).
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
  for (const Polyline& ring : curves_px) {
    Contour c;
    for (const Vec2& p : ring) c.points.push_back({p.x, p.y});
    out.push_back(std::move(c));
  }
  return out;
}

void write_gallery(const Experiment& e, const LevelSetSolution& ours, const std::string& dir) {
  const int s = e.gallery_scale;
  const double px = std::max(e.mask.cols, e.mask.rows);
  cv::Mat grey;
  cv::resize(e.mask, grey, cv::Size(e.mask.cols * s, e.mask.rows * s), 0, 0, cv::INTER_NEAREST);
  grey = grey * 0.4;
  cv::Mat canvas, mesh_layer(grey.size(), CV_8UC3, cv::Scalar::all(0));
  cv::cvtColor(grey, canvas, cv::COLOR_GRAY2BGR);
  // The final adaptive mesh, faint: each edge once per triangle side (shared edges drawn twice is harmless).
  constexpr int kShift = 4;
  const double unit = (1 << kShift) * px * s;
  auto at = [&](Vec2 p) {
    return cv::Point(static_cast<int>(std::lround(p.x * unit - 0.5 * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * unit - 0.5 * (1 << kShift))));
  };
  for (const TriangleVertices& t : ours.mesh.triangle)
    for (int k = 0; k < 3; ++k)
      cv::line(mesh_layer, at(ours.mesh.point[t[k]]), at(ours.mesh.point[t[(k + 1) % 3]]), cv::Scalar::all(255), 1,
               cv::LINE_8, kShift);
  canvas += 0.18 * mesh_layer;
  OverlayStyle style;
  style.thickness_px = s;
  const cv::Mat overlay = draw_overlay(canvas, contours_of(scaled(e.noisy, px * s)),
                                       contours_of(zero_curves_px(ours, px * s)), style);
  const std::string path = dir + "/" + e.name + ".png";
  if (!cv::imwrite(path, overlay, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    std::fprintf(stderr, "bench_paper: cannot write %s\n", path.c_str());
}

// ---------------------------------------------------------------------------------------------------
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
  Options fast;
  fast.min_size_px = 1.0;  // with pixel = kMinSize: the adaptive floor is kMinSize
  Options paper = fast;
  paper.scheme = Scheme::Paper;
  paper.max_steps = settings.paper_cap;

  const std::vector<double> sizes{0.05, 0.025, 0.0125, 0.00625};
  std::vector<MeshRun> uniform_fast, uniform_paper;
  for (double h : sizes) {
    uniform_fast.push_back(median_run([&] { return run_uniform(psi, h, e.lambda, fast); }, settings.repeats));
    if (settings.paper && h > 0.01) uniform_paper.push_back(run_uniform(psi, h, e.lambda, paper));
  }
  const MeshRun adaptive_fast = median_run([&] { return run_adaptive(psi, e.lambda, fast); }, settings.repeats);
  std::optional<MeshRun> adaptive_paper;
  if (settings.paper) adaptive_paper = run_adaptive(psi, e.lambda, paper);

  // --- table in the paper's form ---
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

  // --- the claims, on this experiment ---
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

  // --- the paper's uniform-grid scheme (eq. 3) ---
  const double image_px = std::max(e.mask.cols, e.mask.rows);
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

  // --- peers on the rasterized mask ---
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
      std::vector<Polyline> contour_px;
      for (const Contour& c : result.contours) {
        Polyline ring;
        for (const Point2& p : c.points) ring.push_back({p.x, p.y});
        contour_px.push_back(ring);
      }
      const double dc = baselines::curve_distance(contour_px, clean_px, 0.25).mean;
      all += fmt("%g", radius) + ":" + fmt("%.2f", dm) + "/" + fmt("%.2f", dc) + " ";
      if (dm < best_mask.distance) best_mask = {fmt("%g px radius", radius), dm};
      if (dc < best_contour.distance) best_contour = {fmt("%g px radius", radius), dc};
      if (radius == Options{}.radius_px) default_mask = dm, default_contour = dc;
    }
    std::printf("| ours, mask (pixel edges) | %s | %.2f | radius:mask/contour %s|\n", best_mask.parameter.c_str(),
                best_mask.distance, all.c_str());
    std::printf("| ours, sub-pixel contour | %s | %.2f | |\n", best_contour.parameter.c_str(), best_contour.distance);
    std::printf("| ours, default (radius %g px), mask / contour | | %.2f / %.2f | |\n", Options{}.radius_px, default_mask,
                default_contour);
  }

  if (!settings.gallery.empty()) write_gallery(e, adaptive_fast.solution, settings.gallery);
  summary.memory_mb = peak_memory_mb();
  std::printf("\npeak memory of this experiment (VmHWM): %.1f MB\n", summary.memory_mb);
  return summary;
}

}  // namespace

int main(int argc, char** argv) {
  omp_set_num_threads(1);  // one core: the paper's timings are single-threaded, and so are these
  Settings settings;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) {
        std::fprintf(stderr, "bench_paper: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--only") {
      std::stringstream list(value());
      std::string item;
      while (std::getline(list, item, ',')) settings.only.push_back(item);
    } else if (arg == "--gallery") {
      settings.gallery = value();
    } else if (arg == "--grid") {
      settings.grid = std::atoi(value().c_str());
    } else if (arg == "--image") {
      settings.image = std::atoi(value().c_str());
    } else if (arg == "--paper-cap") {
      settings.paper_cap = std::atol(value().c_str());
    } else if (arg == "--grid-cap") {
      settings.grid_cap = std::atol(value().c_str());
    } else if (arg == "--repeats") {
      settings.repeats = std::max(1, std::atoi(value().c_str()));
    } else if (arg == "--grid-overlay") {
      settings.grid_overlay = true;
    } else if (arg == "--no-paper") {
      settings.paper = false;
    } else if (arg == "--no-peers") {
      settings.peers = false;
    } else if (arg == "--no-grid") {
      settings.grid_flow = false;
    } else {
      std::fprintf(stderr, "bench_paper: unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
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
