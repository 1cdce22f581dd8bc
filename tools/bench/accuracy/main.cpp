// Accuracy against peers (issues 8 and 14): synthetic shapes with a known clean outline, four noise models at
// three levels, fixed seeds, every method scored against the clean shape. Prints figures only (no timings).
//
// Shapes (512 px, scaled to --size): issue 8's nine (circle, rectangle, rotated rectangle, 8-pointed star,
// triangle, annulus, blob, thin bar, components), then the thin-part shapes of issue 14 (a disk with six
// tentacles tapering 8 to 3 px, a spiral band 5 px wide, a comb with teeth 3 to 6 px wide, a vessel tree with
// twigs of 3 to 4 px) and the horse silhouette (samples/skimage_horse.png, CC0).
// Noise models, each at 0.5x, 1x and 2x of issue 8's amplitudes (1x gives issue 8's masks):
//   radial  the outline sampled every 2 px, each sample moved along the normal by uniform [-2, 2] px
//   zigzag  sampled every 1 px, moved along the normal by a triangle wave of amplitude 1.5 px, period 8 px
//   specks  40 foreground specks on the background and 40 pinholes in the foreground, disks of radius 1 to 3 px;
//           at 2x clusters of 1 to 3 disks of radius 1 to 4 px, a quarter of them bumps and bites on the boundary
//   mix     radial at 1.5 px plus 20 specks and 20 pinholes
// Methods: blur + threshold, median, opening + closing, potrace (turdsize x alphamax), each swept, and ours
// (smooth()) at the default, over a radius sweep, and the paper's model at the default radius.
// Metrics (bench/accuracy/metrics.hpp): mean and p95 distance to the clean outline, turning over the clean
// mask's, components wrong. Masks are scored on pixel edges; ours is also scored on its sub-pixel contour and
// potrace on its paths.
//
//   bench_accuracy [--shapes N|NAME[,NAME]|thin] [--noise NAME[,NAME]] [--level F[,F]] [--size PX]
//                  [--no-ours-sweep] [--only-default] [--no-potrace] [--write-cases DIR]
//                  [--polish SIGMA[,SIGMA]] [--data-sigma SIGMA[,SIGMA]]
// --polish and --data-sigma add rows of ours with that one option changed (issue 8's sweeps).
// --no-ours-sweep drops the radius sweep, --only-default also the paper's model: on the thin-part shapes one
// smooth() call costs 10 to 50 times what it costs on issue 8's shapes.
#include "baselines/mask_filters.hpp"
#include "baselines/potrace_trace.hpp"
#include "bench/accuracy/cases.hpp"
#include "bench/accuracy/metrics.hpp"
#include "bench/accuracy/tables.hpp"

#include <curvesmooth/smooth.hpp>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace curvesmooth;
using namespace curvesmooth::bench;

namespace {

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    items.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return items;
}

std::string setting_text(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  std::string shape_list;  // empty: all
  std::vector<std::string> noises = noise_names();
  std::vector<NoiseLevel> levels;
  int size = 512;
  bool ours_sweep = true, with_paper = true, with_potrace = true;
  std::vector<double> polish_sigmas, data_sigmas, min_sizes, band_factors;  // extra rows of ours, one option changed
  std::string write_cases;  // folder: the noisy and clean masks are written there as PNG, then nothing is run
  std::vector<double> level_factors = {0.5, 1.0, 2.0};
  bool only_default = false, no_ours_sweep = false, no_potrace = false;
  CLI::App app{"Accuracy against peers: synthetic and thin-part shapes with ground truth (issues 8 and 14)"};
  app.add_option("--shapes", shape_list, "N (the first N), NAME[,NAME] or thin (default: all)");
  app.add_option("--noise", noises, "noise models: radial, zigzag, specks, mix")->delimiter(',')->check(
      CLI::IsMember(noise_names()));
  app.add_option("--level", level_factors, "noise levels, factors of issue 8's amplitudes")
      ->delimiter(',')
      ->check(CLI::Range(1e-9, 4.0));
  app.add_option("--size", size, "image size, px")->check(CLI::Range(128, 4096));
  app.add_option("--polish", polish_sigmas, "extra rows of ours at these polish sigmas, px")->delimiter(',');
  app.add_option("--data-sigma", data_sigmas, "extra rows of ours at these data sigmas, px")->delimiter(',');
  app.add_option("--min-size", min_sizes, "extra rows of ours at these smallest mesh sizes, px")->delimiter(',');
  app.add_option("--band-factor", band_factors, "extra rows of ours at these mesh band factors (Options::band_factor)")
      ->delimiter(',')
      ->check(CLI::Range(2.0, 4.0));  // what Options accepts
  app.add_option("--write-cases", write_cases, "write the noisy and clean masks as PNG to DIR, then stop");
  app.add_flag("--no-ours-sweep", no_ours_sweep, "drop ours' radius sweep");
  app.add_flag("--only-default", only_default, "ours at the default only (no sweep, no paper model)");
  app.add_flag("--no-potrace", no_potrace, "leave potrace out");
  bool without_thin = false;
  std::vector<double> fixed_radii;
  app.add_option("--fixed-radius", fixed_radii,
                 "extra rows of ours at these fixed radii, px");
  bool radius_auto = false;
  app.add_flag("--radius-auto", radius_auto, "an extra row of ours with the radius read from each mask (--radius auto)");
  app.add_flag("--without-thin", without_thin, "an extra row of ours with keep_thin off (thin parts not kept)");
  CLI11_PARSE(app, argc, argv);
  levels.clear();
  for (double factor : level_factors) levels.push_back({factor});
  ours_sweep = !no_ours_sweep && !only_default;
  with_paper = !only_default;
  with_potrace = !no_potrace;

  // Cases: shapes x noise models x levels, each from its fixed seed.
  const std::vector<Shape> shapes = make_shapes(size, std::string(CURVESMOOTH_SOURCE_DIR) + "/samples/skimage_horse.png");
  std::vector<int> chosen;
  const std::vector<std::string> names = split_list(shape_list);
  for (int s = 0; s < static_cast<int>(shapes.size()); ++s) {
    const bool by_count = !shape_list.empty() && std::all_of(shape_list.begin(), shape_list.end(), ::isdigit);
    if (shape_list.empty() || (by_count && s < std::atoi(shape_list.c_str())) || (shape_list == "thin" && shapes[s].thin) ||
        std::find(names.begin(), names.end(), shapes[s].name) != names.end())
      chosen.push_back(s);
  }
  std::vector<Case> cases;
  for (const NoiseLevel& level : levels)
    for (int s : chosen)
      for (const std::string& noise : noise_names())
        if (std::find(noises.begin(), noises.end(), noise) != noises.end())
          cases.push_back(make_case(shapes[s], s, noise, level, size));
  if (cases.empty()) {
    std::fprintf(stderr, "bench_accuracy: no cases selected (see --help)\n");
    return 2;
  }
  if (!write_cases.empty()) {  // for running single cases through the CLI
    for (const Case& c : cases) {
      const std::string name = write_cases + "/" + c.shape + "_" + c.noise + "_" + c.level.name();
      if (!cv::imwrite(name + ".png", c.mask) || !cv::imwrite(name + ".clean.png", c.clean_mask)) {
        std::fprintf(stderr, "bench_accuracy: cannot write %s.png\n", name.c_str());
        return 1;
      }
    }
    return 0;
  }
  std::vector<Reference> refs;
  for (const Case& c : cases) refs.push_back(make_reference(c.clean, c.clean_mask));

  // Every method at every setting, scored on every case.
  std::vector<Run> runs;
  auto run_filter = [&](const std::string& family, const char* format, const std::vector<double>& values,
                        const std::function<cv::Mat(const cv::Mat&, double)>& filter) {
    for (double v : values) {
      Run run{family, setting_text(format, v), "", false, {}, {}};
      for (std::size_t k = 0; k < cases.size(); ++k) run.mask.push_back(score_mask(filter(cases[k].mask, v), refs[k]));
      runs.push_back(std::move(run));
    }
  };
  {
    Run input{"input (nothing done)", "", "", false, {}, {}};
    for (std::size_t k = 0; k < cases.size(); ++k) input.mask.push_back(score_mask(cases[k].mask, refs[k]));
    runs.push_back(std::move(input));
  }
  run_filter("blur + threshold", "sigma %g px", {1, 2, 3, 4, 6, 8},
             [](const cv::Mat& m, double v) { return baselines::blur_threshold(m, v); });
  run_filter("median filter", "window %g px", {3, 5, 9, 13, 17, 25},
             [](const cv::Mat& m, double v) { return baselines::median_filter(m, static_cast<int>(v)); });
  run_filter("open + close", "disk radius %g px", {1, 2, 3, 4, 6},
             [](const cv::Mat& m, double v) { return baselines::open_close(m, static_cast<int>(v)); });
  std::fprintf(stderr, "raster peers done: %zu cases\n", cases.size());

  // Potrace on a PBM of the mask; its paths are its curve, their even-odd raster its mask.
  if (with_potrace && !baselines::potrace_available()) {
    std::printf("potrace: not found on PATH, the peer is skipped (Debian: apt-get install potrace)\n");
    with_potrace = false;
  }
  if (with_potrace) {
    char pattern[] = "/tmp/bench_accuracy_XXXXXX";
    const char* work_dir = mkdtemp(pattern);
    if (!work_dir) {
      std::fprintf(stderr, "bench_accuracy: cannot make a temporary folder\n");
      return 1;
    }
    for (int turdsize : {2, 10, 40, 150, 400})
      for (double alphamax : {0.5, 1.0, 1.334}) {
        baselines::PotraceSettings settings;
        settings.turdsize = turdsize, settings.alphamax = alphamax;
        Run run{"potrace", "turdsize " + std::to_string(turdsize) + setting_text(", alphamax %g", alphamax), "paths",
                true, {}, {}};
        for (std::size_t k = 0; k < cases.size(); ++k) {
          const std::vector<Polyline> paths = baselines::potrace_trace(cases[k].mask, settings, work_dir);
          const cv::Mat mask = rasterize_px(paths, size);
          run.curve.push_back(score_curves(paths, mask, refs[k]));
          run.mask.push_back(score_mask(mask, refs[k]));
        }
        runs.push_back(std::move(run));
      }
    std::filesystem::remove_all(work_dir);
    std::fprintf(stderr, "potrace done\n");
  }

  // Ours through smooth(), on its mask and on its sub-pixel contour: the default, a radius sweep of the default
  // model (its best radius per level is "ours, best single radius"), and the paper's model at the default radius.
  const Options defaults;
  auto run_ours = [&](const std::string& family, const std::string& setting, const Options& options) {
    Run run{family, setting, "contour", false, {}, {}};
    const auto start = std::chrono::steady_clock::now();
    long vertices = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Result result = smooth(cases[k].mask, options);
      vertices += result.report.vertices;
      run.mask.push_back(score_mask(result.mask, refs[k]));
      run.curve.push_back(score_curves(contour_polylines(result.contours), result.mask, refs[k]));
    }
    // The cost of a setting next to its accuracy: wall seconds and mesh vertices summed over the cases.
    std::fprintf(stderr, "%s, %s done: %.1f s, %ld vertices\n", family.c_str(), setting.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), vertices);
    return run;
  };
  const std::string default_text = (defaults.radius_px > 0.0 ? setting_text("radius %g px", defaults.radius_px)
                                                               : std::string("radius read from the mask")) +
                                   setting_text(", polish %g px", defaults.polish_px) +
                                   setting_text(", data sigma %g px", defaults.data_sigma_px);
  const Run ours_default = run_ours("ours, default", default_text, defaults);
  runs.push_back(ours_default);
  if (ours_sweep) {
    for (double radius : {2.0, 4.0, 6.0, 8.0, 12.0}) {
      Options o = defaults;
      o.radius_px = radius;
      runs.push_back(run_ours("ours, best single radius", setting_text("radius %g px", radius), o));
    }
  }
  for (double sigma : polish_sigmas) {
    Options o = defaults;
    o.polish_px = sigma;
    runs.push_back(run_ours(setting_text("ours, polish %g px", sigma), setting_text("polish %g px", sigma), o));
  }
  for (double sigma : data_sigmas) {
    Options o = defaults;
    o.data_sigma_px = sigma;
    runs.push_back(run_ours(setting_text("ours, data sigma %g px", sigma), setting_text("data sigma %g px", sigma), o));
  }
  for (double px : min_sizes) {
    Options o = defaults;
    o.min_size_px = px;
    runs.push_back(run_ours(setting_text("ours, min size %g px", px), default_text + setting_text(", min size %g px", px), o));
  }
  for (double factor : band_factors) {
    Options o = defaults;
    o.band_factor = factor;
    runs.push_back(run_ours(setting_text("ours, band factor %g", factor), default_text + setting_text(", band factor %g", factor), o));
  }
  if (radius_auto) {
    Options o = defaults;
    o.radius_auto = true;
    runs.push_back(run_ours("ours, radius auto", "radius read from the mask", o));
  }
  for (double radius : fixed_radii) {
    Options o = defaults;
    o.radius_px = radius;
    runs.push_back(run_ours(setting_text("ours, radius %g px", radius), setting_text("radius %g px", radius), o));
    for (double px : min_sizes) {  // with --min-size too: each radius at each smallest mesh size
      o.min_size_px = px;
      const std::string setting = setting_text("radius %g px", radius) + setting_text(", min size %g px", px);
      runs.push_back(run_ours("ours, " + setting, setting, o));
    }
  }
  if (without_thin) {
    Options o = defaults;
    o.keep_thin = false;
    runs.push_back(run_ours("ours, without thin parts", default_text, o));
  }
  if (with_paper) {
    Options paper = defaults;
    paper.model = Model::Paper;
    runs.push_back(run_ours("ours, paper model", "radius read from the mask", paper));
  }

  std::printf("# bench_accuracy: %zu cases (%d px): %zu shapes x %zu noise models x %zu levels\n", cases.size(), size,
              chosen.size(), noises.size(), levels.size());
  print_tables(cases, runs, levels, noises, size);
  return 0;
}
