// Speed and peak memory of the default pipeline against three yardsticks (issue 15, "What must be shown").
//
// The pipeline timed is what a user of the command line runs: the PNG decoded by its codecs (tools/cli/
// image_codecs.hpp, cv::imdecode's pixels), the smoothing, the mask encoded by them (cv::imencode's bytes) and
// written, and for ours the contours as GeoJSON, into a temporary folder. Inputs:
//   scene-N     one synthetic scene (a noisy seven-pointed star and three noisy disks, specks and pinholes of
//               1-2 px) rendered at N px (--sizes); shapes and boundary noise scale with N, specks stay pixel
//               noise. The clean polylines are the truth: "mean px" is the symmetric mean distance between the
//               output mask's pixel-edge boundary and them (baselines::curve_distance, samples every 0.25 px).
//   bbbc039     samples/bbbc039_crop.png (U2OS nuclei, 232 px) tiled to 2048 px; no truth.
//   labels      a 1000 x 1000 16-bit label image of 2500 touching, Voronoi-ish cells; no truth.
// Methods (ours at its defaults, the radius read from each image; the yardsticks at R = 4 px, the radius ours
// used by default before it read it from the data):
//   ours             smooth() (smooth_labels() for labels) with default options, on one core: one solver thread,
//                    OpenMP's other loops (and the labels' tasks) and OpenCV's pool on one thread too
//   ours, all cores  the same with Options::threads = 0 and every pool at all cores; its note says whether it
//                    wrote the same bytes
//   blur+threshold   Gaussian blur, sigma = R, threshold at 1/2 (baselines::blur_threshold)
//   median           median filter, window 2 R + 1 (baselines::median_filter)
//   grid TV-L1       the same TV-L1 model, lambda_px = 2 / R, on the pixel grid by Chambolle-Pock to the
//                    product's gap rule 1e-5 (baselines::grid_tv_l1), one thread
// The yardsticks see a label image one label at a time, on the crop smooth_labels() would use (its bounding box
// grown by 3 R + 2 px); a pixel goes to the first label that claims it.
// Each row runs in its own fork()ed child, which reports its wall time, its peak resident memory
// (getrusage ru_maxrss after the work, before scoring) and its figures through a pipe. The parent does no image
// work itself, so a child starts small, and no OpenMP or OpenCV thread pool exists before a fork.
// Seconds: median of 3 runs, except one run for the grid TV-L1 and for ours when its first run took over 10 s.
//
//   bench_speed [--sizes 512,1024,2048,4096] [--only NAME] [--grid-cap STEPS] [--keep]
//   --only runs the rows whose "case method" contains NAME (e.g. scene-1024, bbbc, grid, "labels ours").
#include "baselines/curve_distance.hpp"
#include "baselines/grid_tv_l1.hpp"
#include "baselines/mask_filters.hpp"
#include "cli/huge_pages.hpp"
#include "cli/image_codecs.hpp"
#include "cli/keep_freed_memory.hpp"
#include "front/mask_boundary.hpp"
#include "io/json_enums.hpp"
#include "seconds_since.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <curvesmooth/contours.hpp>
#include <curvesmooth/labels.hpp>
#include <curvesmooth/smooth.hpp>

#include <CLI/CLI.hpp>
#include <omp.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

const double kRadiusPx = 4.0;
const int kLabelSide = 1000;
const int kBbbcSide = 2048;

// ---------------------------------------------------------------------------------------------------------------
// Inputs

struct Scene {
  cv::Mat mask;                    // CV_8UC1, 255 = foreground
  std::vector<Polyline> clean_px;  // the truth, pixel units
};

// The scene in normalized units (image side 1), so every size shows the same picture: curve points every 0.002,
// radial noise up to 0.002 (1 px at 512, 8 px at 4096). Specks and pinholes are 1-2 px at every size, as many
// per area, so that they stay below the smoothing scale R everywhere.
Scene make_scene(int size) {
  constexpr double kSpacing = 0.002, kNoise = 0.002;
  struct Disk {
    Vec2 centre;
    double r;
  };
  const Vec2 star_centre{0.40, 0.45};
  const Disk disks[] = {{{0.82, 0.22}, 0.09}, {{0.80, 0.75}, 0.11}, {{0.25, 0.84}, 0.07}};
  std::vector<Polyline> clean, noisy;
  clean.push_back(synthetic::star(star_centre, 0.28, 0.13, 7, 80));
  noisy.push_back(synthetic::radial_noise(clean.back(), star_centre, kNoise, 15));
  for (std::uint32_t k = 0; k < 3; ++k) {
    const int points = std::max(64, static_cast<int>(2 * M_PI * disks[k].r / kSpacing));
    clean.push_back(synthetic::circle(disks[k].centre, disks[k].r, points));
    noisy.push_back(synthetic::radial_noise(clean.back(), disks[k].centre, kNoise, 16 + k));
  }
  Scene scene;
  scene.clean_px = scaled(clean, size);
  // fillPoly puts integer coordinates at pixel centres; ours are pixel-corner based (geometry.hpp): shift by 1/2.
  constexpr int kShift = 8;
  std::vector<std::vector<cv::Point>> polygons;
  for (const Polyline& ring : scaled(noisy, size)) {
    polygons.emplace_back();
    for (const Vec2& p : ring)
      polygons.back().emplace_back(static_cast<int>(std::lround((p.x - 0.5) * (1 << kShift))),
                                   static_cast<int>(std::lround((p.y - 0.5) * (1 << kShift))));
  }
  scene.mask = cv::Mat(size, size, CV_8UC1, cv::Scalar(0));
  cv::fillPoly(scene.mask, polygons, cv::Scalar(255), cv::LINE_8, kShift);
  const cv::Mat shapes = scene.mask.clone();
  std::mt19937 random(2009);
  std::uniform_int_distribution<int> where(2, size - 3), radius(1, 2);
  const int each = static_cast<int>(std::lround(30.0 * size * size / (512.0 * 512.0)));
  for (int specks = 0, pinholes = 0; specks < each || pinholes < each;) {
    const cv::Point at(where(random), where(random));
    const int r = radius(random);
    const bool on_foreground = shapes.at<std::uint8_t>(at) != 0;
    if (on_foreground && pinholes < each) {
      cv::circle(scene.mask, at, r, cv::Scalar(0), cv::FILLED, cv::LINE_8);
      ++pinholes;
    } else if (!on_foreground && specks < each) {
      cv::circle(scene.mask, at, r, cv::Scalar(255), cv::FILLED, cv::LINE_8);
      ++specks;
    }
  }
  return scene;
}

// The real nucleus mask repeated until it covers kBbbcSide px, then cropped to it.
cv::Mat make_bbbc039_tiled() {
  const std::string path = std::string(CURVESMOOTH_SOURCE_DIR) + "/samples/bbbc039_crop.png";
  const cv::Mat tile = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (tile.empty()) throw IoError("cannot read " + path);
  cv::Mat tiled;
  cv::repeat(tile != 0, kBbbcSide / tile.rows + 1, kBbbcSide / tile.cols + 1, tiled);
  return tiled(cv::Rect(0, 0, kBbbcSide, kBbbcSide)).clone();
}

// 2500 cells, ids 1..2500, one per seed on a jittered 20 px lattice: a pixel belongs to its nearest seed when it
// is within that seed's wobbly radius (6 to 11 px), so neighbours touch along Voronoi edges and gaps remain.
cv::Mat make_label_image() {
  constexpr int kCell = 20, kPerRow = kLabelSide / kCell;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-4.0, 4.0), radius(6.0, 11.0), phase(0.0, 2 * M_PI);
  struct Seed {
    Vec2 at;
    double r, phase;
  };
  std::vector<Seed> seeds;
  for (int k = 0; k < kPerRow * kPerRow; ++k) {
    const Vec2 at{(k % kPerRow + 0.5) * kCell + jitter(random), (k / kPerRow + 0.5) * kCell + jitter(random)};
    seeds.push_back({at, radius(random), phase(random)});
  }
  cv::Mat labels(kLabelSide, kLabelSide, CV_16UC1, cv::Scalar(0));
  for (int row = 0; row < kLabelSide; ++row)
    for (int column = 0; column < kLabelSide; ++column) {
      const Vec2 p{column + 0.5, row + 0.5};
      const int cell_x = column / kCell, cell_y = row / kCell;
      int nearest = -1;
      double best = std::numeric_limits<double>::infinity();
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cell_x + dx, y = cell_y + dy;
          if (x < 0 || y < 0 || x >= kPerRow || y >= kPerRow) continue;
          const double d = distance(p, seeds[y * kPerRow + x].at);
          if (d < best) best = d, nearest = y * kPerRow + x;
        }
      const Seed& seed = seeds[nearest];
      const double angle = std::atan2(p.y - seed.at.y, p.x - seed.at.x);
      if (best < seed.r * (1.0 + 0.12 * std::sin(5 * angle + seed.phase)))
        labels.at<std::uint16_t>(row, column) = static_cast<std::uint16_t>(nearest + 1);
    }
  return labels;
}

// ---------------------------------------------------------------------------------------------------------------
// Cases, methods and what a child reports

enum class Input { Scene, Bbbc039, Labels };
enum class Method { Ours, OursAllCores, BlurThreshold, Median, GridTvL1 };

struct Case {
  std::string name;
  Input input;
  int size;  // scene: its side in px
  std::string path;
};

const char* method_name(Method method) {
  switch (method) {
    case Method::Ours: return "ours";
    case Method::OursAllCores: return "ours, all cores";
    case Method::BlurThreshold: return "blur+threshold";
    case Method::Median: return "median";
    case Method::GridTvL1: return "grid TV-L1";
  }
  return "?";
}

// Sent through the pipe as bytes, so it holds no pointers.
struct Figures {
  bool ok = false;
  double seconds = 0.0;  // median wall time of the pipeline
  int runs = 0;
  long vertices = -1;  // ours only
  double peak_mb = 0.0;
  double mean_px = std::numeric_limits<double>::quiet_NaN();  // scene only
  char note[200] = {};
};

double peak_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux: kilobytes
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw IoError("cannot write " + path);
}

// A file's bytes (the input to decode, or two rows' outputs to compare).
std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

cv::Mat read_input(const Case& c) {
  const std::string text = read_bytes(c.path);
  cv::Mat image = cli::decode_image(std::vector<unsigned char>(text.begin(), text.end()));
  if (image.empty()) throw IoError("cannot read " + c.path);
  return image;
}

void write_mask(const std::string& path, const cv::Mat& mask) {
  std::vector<unsigned char> bytes;
  if (!cli::encode_image(".png", mask, bytes)) throw IoError("cannot encode " + path);
  write_text(path, std::string(bytes.begin(), bytes.end()));
}

// A mask smoother applied to a label image label by label, on the crop smooth_labels() would use.
cv::Mat per_label(const cv::Mat& labels, const std::function<cv::Mat(const cv::Mat&)>& smoother) {
  std::vector<cv::Rect> box;
  for (int row = 0; row < labels.rows; ++row)
    for (int column = 0; column < labels.cols; ++column) {
      const int label = labels.at<std::uint16_t>(row, column);
      if (label == 0) continue;
      if (label >= static_cast<int>(box.size())) box.resize(label + 1);
      box[label] |= cv::Rect(column, row, 1, 1);
    }
  const int margin = static_cast<int>(std::ceil(3 * kRadiusPx + 2));
  const cv::Rect image(0, 0, labels.cols, labels.rows);
  cv::Mat out(labels.size(), labels.type(), cv::Scalar(0));
  for (int label = 1; label < static_cast<int>(box.size()); ++label) {
    if (box[label].empty()) continue;
    const cv::Rect crop =
        cv::Rect(box[label].x - margin, box[label].y - margin, box[label].width + 2 * margin,
                 box[label].height + 2 * margin) & image;
    const cv::Mat smoothed = smoother(labels(crop) == label);
    cv::Mat target = out(crop);
    cv::Mat unclaimed = (target == 0) & (smoothed != 0);
    target.setTo(label, unclaimed);
  }
  return out;
}

double mean_distance_px(const cv::Mat& mask, const std::vector<Polyline>& truth) {
  return baselines::curve_distance(mask_boundary(mask), truth, 0.25).mean;
}

// One row: the pipeline `runs` times (median seconds), the peak memory, then the score against the truth.
Figures run_row(const Case& c, Method method, const std::string& folder, long grid_cap) {
  Figures figures;
  const bool labels = c.input == Input::Labels;
  // Three runs, or one for the grid TV-L1 and for a run of ours that took over kOneRunSeconds.
  constexpr double kOneRunSeconds = 10.0;
  const int max_runs = method == Method::GridTvL1 ? 1 : 3;
  const std::string out = folder + "/" + c.name + "-" + std::to_string(static_cast<int>(method));
  const int window = 2 * static_cast<int>(std::lround(kRadiusPx)) + 1;
  baselines::GridTvL1Settings grid_settings;
  grid_settings.max_steps = grid_cap;
  long grid_steps = 0, grid_capped = 0;
  double grid_gap = 0.0;
  auto grid = [&](const cv::Mat& mask) {
    const baselines::GridTvL1Result r = baselines::grid_tv_l1(mask, 2.0 / kRadiusPx, grid_settings);
    grid_steps = std::max(grid_steps, r.steps);
    grid_gap = std::max(grid_gap, r.gap);
    grid_capped += !r.converged && r.steps > 0;
    return r.mask;
  };
  auto blur = [](const cv::Mat& mask) { return baselines::blur_threshold(mask, kRadiusPx); };
  auto median_of = [window](const cv::Mat& mask) { return baselines::median_filter(mask, window); };

  // Every row on one core (the solver, OpenMP's other loops, the labels' tasks and OpenCV's own pool), but ours with
  // all cores, which must write the same bytes.
  const bool ours = method == Method::Ours || method == Method::OursAllCores;
  Options options;
  options.threads = method == Method::OursAllCores ? 0 : 1;
  if (method != Method::OursAllCores) omp_set_num_threads(1), cv::setNumThreads(1);
  std::vector<double> seconds;
  cv::Mat result_mask;
  for (int run = 0; run < max_runs; ++run) {
    if (ours && !seconds.empty() && seconds.front() > kOneRunSeconds) break;
    result_mask.release();  // the last run's output is not this run's memory
    const auto start = std::chrono::steady_clock::now();
    const cv::Mat input = read_input(c);
    if (ours && labels) {
      LabelOptions label_options;
      label_options.smoothing = options;
      const LabelResult r = smooth_labels(input, label_options);
      write_mask(out + ".png", r.labels);
      write_text(out + ".geojson", label_contours_to_geojson(r));
      long vertices = 0;
      int survivors = 0;
      for (const LabelStats& s : r.per_label) vertices += s.report.vertices, survivors += s.output_pixels > 0;
      figures.vertices = vertices;
      std::snprintf(figures.note, sizeof figures.note, "%zu labels in, %d out; OpenMP over labels",
                    r.per_label.size(), survivors);
    } else if (ours) {
      const Result r = smooth(input, options);
      write_mask(out + ".png", r.mask);
      write_text(out + ".geojson", contours_to_geojson(r.contours));
      figures.vertices = r.report.vertices;
      std::snprintf(figures.note, sizeof figures.note, "%zu cycles, stop %s, last gap %.1e", r.report.cycles.size(),
                    stop_name(r.report.stop).c_str(), r.report.cycles.empty() ? 0.0 : r.report.cycles.back().gap);
      result_mask = r.mask;
    } else {
      std::function<cv::Mat(const cv::Mat&)> smoother = method == Method::BlurThreshold ? std::function(blur)
                                                        : method == Method::Median      ? std::function(median_of)
                                                                                        : std::function(grid);
      const cv::Mat output = labels ? per_label(input, smoother) : smoother(input);
      write_mask(out + ".png", output);
      result_mask = output;
    }
    seconds.push_back(seconds_since(start));
  }
  figures.runs = static_cast<int>(seconds.size());
  figures.seconds = median(seconds);
  figures.peak_mb = peak_mb();
  if (method == Method::GridTvL1)
    std::snprintf(figures.note, sizeof figures.note, "%s%ld steps, gap %.1e%s", labels ? "at most " : "", grid_steps,
                  grid_gap, grid_capped ? " (step cap)" : "");
  if (method == Method::OursAllCores) {
    const std::string one_thread = folder + "/" + c.name + "-" + std::to_string(static_cast<int>(Method::Ours));
    const std::string verdict = !std::filesystem::exists(one_thread + ".png") ? "; the 1-thread row did not run"
                                : read_bytes(one_thread + ".png") == read_bytes(out + ".png") &&
                                        read_bytes(one_thread + ".geojson") == read_bytes(out + ".geojson")
                                    ? "; same bytes as 1 thread"
                                    : "; NOT the bytes of 1 thread";
    std::strncat(figures.note, verdict.c_str(), sizeof figures.note - std::strlen(figures.note) - 1);
  }
  if (c.input == Input::Scene) figures.mean_px = mean_distance_px(result_mask, make_scene(c.size).clean_px);
  figures.ok = true;
  return figures;
}

// ---------------------------------------------------------------------------------------------------------------
// Children

bool write_all(int fd, const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(fd, bytes, size);
    if (n <= 0) return false;
    bytes += n, size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Runs `work` in a fork()ed child and returns what it sent back; a child that dies says how.
Figures in_child(const std::function<Figures()>& work) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    curvesmooth::cli::keep_freed_memory();  // as the command line does: its work is what is timed
    Figures figures;
    try {
      figures = work();
    } catch (const std::exception& e) {
      figures.ok = false;
      std::snprintf(figures.note, sizeof figures.note, "failed: %s", e.what());
    }
    const bool sent = write_all(fds[1], &figures, sizeof figures);
    close(fds[1]);
    _exit(sent ? 0 : 1);
  }
  close(fds[1]);
  Figures figures;
  std::size_t got = 0;
  char* bytes = reinterpret_cast<char*>(&figures);
  while (got < sizeof figures) {
    const ssize_t n = read(fds[0], bytes + got, sizeof figures - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got < sizeof figures) {
    figures = Figures{};
    if (WIFSIGNALED(status))
      std::snprintf(figures.note, sizeof figures.note, "child killed by signal %d", WTERMSIG(status));
    else
      std::snprintf(figures.note, sizeof figures.note, "child exited with %d", WEXITSTATUS(status));
  }
  return figures;
}

std::string cell(double value, const char* format) {
  if (std::isnan(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  curvesmooth::cli::restart_with_huge_pages(argv);  // as the command line does; the forked rows inherit it
  CLI::App app{"bench_speed: speed and peak memory of the default pipeline and three yardsticks"};
  std::vector<int> sizes{512, 1024, 2048, 4096};
  std::string only;
  long grid_cap = 200000;
  bool keep = false;
  app.add_option("--sizes", sizes, "sides of the synthetic scene, px")->delimiter(',')->check(CLI::Range(16, 16384));
  app.add_option("--only", only, "run the rows whose \"case method\" contains this");
  app.add_option("--grid-cap", grid_cap, "iteration cap of the grid TV-L1")->check(CLI::PositiveNumber);
  app.add_flag("--keep", keep, "keep the temporary folder of inputs and outputs");
  CLI11_PARSE(app, argc, argv);

  std::string pattern = (std::filesystem::temp_directory_path() / "bench_speed.XXXXXX").string();
  if (!mkdtemp(pattern.data())) {
    std::fprintf(stderr, "bench_speed: cannot make a temporary folder\n");
    return 1;
  }
  const std::string folder = pattern;

  std::vector<Case> cases;
  for (int size : sizes)
    cases.push_back({"scene-" + std::to_string(size), Input::Scene, size, folder + "/scene-" + std::to_string(size) + ".png"});
  cases.push_back({"bbbc039-" + std::to_string(kBbbcSide), Input::Bbbc039, kBbbcSide, folder + "/bbbc039.png"});
  cases.push_back({"labels-" + std::to_string(kLabelSide), Input::Labels, kLabelSide, folder + "/labels.png"});
  const Method methods[] = {Method::Ours, Method::OursAllCores, Method::BlurThreshold, Method::Median, Method::GridTvL1};
  auto selected = [&](const Case& c, Method m) {
    return (c.name + " " + method_name(m)).find(only) != std::string::npos;
  };

  // The inputs, made in a child too (OpenCV's thread pool must not start in the parent).
  const Figures prepared = in_child([&] {
    for (const Case& c : cases) {
      if (std::none_of(std::begin(methods), std::end(methods), [&](Method m) { return selected(c, m); })) continue;
      const cv::Mat image = c.input == Input::Scene     ? make_scene(c.size).mask
                            : c.input == Input::Bbbc039 ? make_bbbc039_tiled()
                                                        : make_label_image();
      write_mask(c.path, image);
    }
    Figures figures;
    figures.ok = true;
    return figures;
  });
  if (!prepared.ok) {
    std::fprintf(stderr, "bench_speed: making the inputs: %s\n", prepared.note);
    return 1;
  }
  const Figures idle = in_child([] {
    Figures figures;
    figures.peak_mb = peak_mb();
    figures.ok = true;
    return figures;
  });

  std::printf("R = %.1f px (default Options); blur sigma = R, median window %d, grid TV-L1 lambda_px = %.3f, gap 1e-5\n",
              kRadiusPx, 2 * static_cast<int>(std::lround(kRadiusPx)) + 1, 2.0 / kRadiusPx);
  std::printf("a child that does nothing peaks at %.1f MB; every row's peak includes it\n\n", idle.peak_mb);
  std::printf("| case | method | seconds | runs | vertices | peak MB | mean px | notes |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---|\n");
  const auto start = std::chrono::steady_clock::now();
  for (const Case& c : cases)
    for (Method method : methods) {
      if (!selected(c, method)) continue;
      const Figures f = in_child([&] { return run_row(c, method, folder, grid_cap); });
      std::printf("| %s | %s | %s | %d | %s | %s | %s | %s |\n", c.name.c_str(), method_name(method),
                  f.ok ? cell(f.seconds, "%.3f").c_str() : "-", f.runs,
                  f.vertices >= 0 ? std::to_string(f.vertices).c_str() : "-",
                  f.ok ? cell(f.peak_mb, "%.0f").c_str() : "-", cell(f.mean_px, "%.2f").c_str(), f.note);
      std::fflush(stdout);
    }
  std::printf("\nbench total %.1f s%s%s\n", seconds_since(start), keep ? "; outputs in " : "", keep ? folder.c_str() : "");
  if (!keep) std::filesystem::remove_all(folder);
  return 0;
}
