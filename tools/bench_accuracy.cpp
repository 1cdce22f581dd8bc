// Accuracy against peers (issue 8): synthetic shapes with a known clean outline, four noise models, fixed
// seeds, and every method scored against the clean shape.
//
// Cases (512 px): 9 shapes (circle, rectangle, rotated rectangle, 8-pointed star, triangle, annulus, blob,
// thin bar, several components) x 4 noise models:
//   radial  the clean outline sampled every 2 px, each sample moved along the normal by uniform [-2, 2] px (the
//           paper's radial noise; along the normal so that non-star-shaped outlines do not fold)
//   zigzag  sampled every 1 px, moved along the normal by a triangle wave of amplitude 1.5 px, period 8 px
//   specks  the clean mask plus 40 foreground specks outside and 40 pinholes inside, disks of radius 1 to 3 px
//   mix     radial at 1.5 px plus 20 specks and 20 pinholes
// Methods: Gaussian blur + threshold, median filter, opening + closing (each swept over a small grid), and ours
// (smooth(), radius_px swept, the default, and the default with corners = true).
// Metrics, in pixels, against the clean outline:
//   mean     mean symmetric boundary distance (curve_distance, samples every 0.25 px)
//   p95      95th-percentile Hausdorff: the larger of the two directed 95th percentiles of point-to-curve distance
//   turning  total |turning angle| of the output's boundary over the clean mask's, both measured the same way:
//            pixel-edge boundary resampled every 1 px, coordinates smoothed by a Gaussian of sigma 2 px along the
//            ring (which removes the 45-degree staircase), then the sum of |angle| between successive chords
//   comp     components wrong: |foreground components - clean's| + |holes - clean's|
// Every method is scored on its output mask (pixel edges). Ours is also scored on its sub-pixel contours.
// A method whose output is empty gets a distance of kMissingPx.
//
//   bench_accuracy [--shapes N] [--noise NAME[,NAME]] [--no-ours-sweep] [--polish SIGMA[,SIGMA]] [--write-cases DIR] [--size PX] [--only-default] [--data-sigma SIGMA[,SIGMA]]
//   Default: all 36 cases; about 3 minutes on 2 cores.
#include "baselines/curve_distance.hpp"
#include "baselines/mask_filters.hpp"
#include "front/mask_boundary.hpp"
#include "level_set/signed_distance.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <curvesmooth/smooth.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

int kImage = 512;  // image side in px (--size); the shapes are drawn for 512 px and scaled, the noise is not
constexpr double kMissingPx = 50.0;  // distance charged for an empty output (clean shapes are never empty)

// Pixel (c, r) is foreground when its centre is inside the curves (even-odd rule), curves in pixel units.
cv::Mat rasterize_px(const std::vector<Polyline>& curves_px) {
  const EvenOddRule rule(curves_px);
  cv::Mat mask(kImage, kImage, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < kImage; ++r)
    for (int c = 0; c < kImage; ++c)
      if (rule.inside({c + 0.5, r + 0.5})) mask.at<std::uint8_t>(r, c) = 255;
  return mask;
}

// ---------------------------------------------------------------------------------------------------
// Shapes, in pixel units of a 512 px square.
Polyline polygon_px(const std::vector<Vec2>& corners) { return synthetic::polygon(corners, 1); }

Polyline rectangle_px(Vec2 centre, double w, double h, double angle) {
  std::vector<Vec2> corners;
  const double c = std::cos(angle), s = std::sin(angle);
  for (Vec2 q : {Vec2{-w / 2, -h / 2}, Vec2{w / 2, -h / 2}, Vec2{w / 2, h / 2}, Vec2{-w / 2, h / 2}})
    corners.push_back({centre.x + c * q.x - s * q.y, centre.y + s * q.x + c * q.y});
  return polygon_px(corners);
}

Polyline reversed(Polyline ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

struct Shape {
  std::string name;
  std::vector<Polyline> clean;  // pixel units; corners kept exact (polygon vertices)
};

std::vector<Shape> shapes() {
  const Vec2 c{256, 256};
  std::vector<Shape> all;
  all.push_back({"circle", {synthetic::circle(c, 150, 942)}});
  all.push_back({"rectangle", {rectangle_px(c, 300, 200, 0)}});
  all.push_back({"rotated rectangle", {rectangle_px(c, 300, 180, 30 * M_PI / 180)}});
  all.push_back({"star", {synthetic::star(c, 200, 100, 8, 1)}});
  {
    std::vector<Vec2> corners;
    for (int k = 0; k < 3; ++k) {
      const double a = -M_PI / 2 + 2 * M_PI * k / 3;
      corners.push_back({256 + 200 * std::cos(a), 282 + 200 * std::sin(a)});
    }
    all.push_back({"triangle", {polygon_px(corners)}});
  }
  all.push_back({"annulus", {synthetic::circle(c, 180, 1131), reversed(synthetic::circle(c, 90, 565))}});
  {
    Polyline blob;
    for (int k = 0; k < 1000; ++k) {
      const double t = 2 * M_PI * k / 1000;
      const double r = 140 * (1 + 0.22 * std::cos(3 * t) + 0.12 * std::sin(5 * t + 0.7));
      blob.push_back({256 + r * std::cos(t), 256 + r * std::sin(t)});
    }
    all.push_back({"blob", {blob}});
  }
  all.push_back({"thin bar", {rectangle_px(c, 380, 16, 20 * M_PI / 180)}});
  all.push_back({"components",
                 {synthetic::circle({130, 130}, 70, 440), synthetic::circle({380, 140}, 50, 314),
                  synthetic::circle({140, 380}, 35, 220), synthetic::circle({390, 390}, 80, 503),
                  rectangle_px({260, 260}, 40, 40, 0.3)}});
  const double scale = kImage / 512.0;
  for (Shape& shape : all)
    for (Polyline& ring : shape.clean)
      for (Vec2& p : ring) p = scale * p;
  return all;
}

// ---------------------------------------------------------------------------------------------------
// Noise.
Polyline resample(const Polyline& ring, double spacing) { return baselines::sample_curves({ring}, spacing); }

// Unit normal at each point from its neighbours.
std::vector<Vec2> normals(const Polyline& ring) {
  std::vector<Vec2> out;
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 t = ring[(k + 1) % n] - ring[(k + n - 1) % n];
    const double l = norm(t);
    out.push_back(l > 0 ? Vec2{-t.y / l, t.x / l} : Vec2{0, 0});
  }
  return out;
}

Polyline normal_noise(const Polyline& clean, double amplitude, std::mt19937& random) {
  const Polyline ring = resample(clean, 2.0);
  const std::vector<Vec2> n = normals(ring);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Polyline out;
  for (std::size_t k = 0; k < ring.size(); ++k) out.push_back(ring[k] + noise(random) * n[k]);
  return out;
}

Polyline zigzag(const Polyline& clean, double amplitude, double period, std::mt19937& random) {
  const Polyline ring = resample(clean, 1.0);
  const std::vector<Vec2> n = normals(ring);
  double s = std::uniform_real_distribution<double>(0, period)(random);  // random phase per ring
  Polyline out;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const double u = std::fmod(s / period, 1.0);
    const double wave = u < 0.5 ? 4 * u - 1 : 3 - 4 * u;  // triangle wave in [-1, 1]
    out.push_back(ring[k] + amplitude * wave * n[k]);
    s += distance(ring[k], ring[(k + 1) % ring.size()]);
  }
  return out;
}

// Disks of radius 1 to 3 px: `specks` foreground ones centred on background, `pinholes` background ones centred on
// foreground of the clean mask.
void add_specks(cv::Mat& mask, const cv::Mat& clean, int specks, int pinholes, std::mt19937& random) {
  std::uniform_real_distribution<double> where(4, kImage - 4), size(1.0, 3.0);
  for (int placed = 0, want = specks + pinholes; placed < want;) {
    const int x = static_cast<int>(where(random)), y = static_cast<int>(where(random));
    const bool speck = placed < specks;
    if ((clean.at<std::uint8_t>(y, x) != 0) == speck) continue;
    cv::circle(mask, {x, y}, static_cast<int>(std::lround(size(random))), cv::Scalar(speck ? 255 : 0), cv::FILLED,
               cv::LINE_8);
    ++placed;
  }
}

struct Case {
  std::string shape, noise;
  std::vector<Polyline> clean;  // pixel units
  cv::Mat clean_mask, mask;
};

const std::vector<std::string> kNoises = {"radial", "zigzag", "specks", "mix"};

Case make_case(const Shape& shape, int shape_index, const std::string& noise, int noise_index) {
  Case c{shape.name, noise, shape.clean, rasterize_px(shape.clean), {}};
  std::mt19937 random(1000u * static_cast<unsigned>(shape_index + 1) + static_cast<unsigned>(noise_index));
  std::vector<Polyline> noisy;
  if (noise == "radial" || noise == "mix") {
    for (const Polyline& ring : shape.clean) noisy.push_back(normal_noise(ring, noise == "radial" ? 2.0 : 1.5, random));
  } else if (noise == "zigzag") {
    for (const Polyline& ring : shape.clean) noisy.push_back(zigzag(ring, 1.5, 8.0, random));
  }
  c.mask = noisy.empty() ? c.clean_mask.clone() : rasterize_px(noisy);
  if (noise == "specks") add_specks(c.mask, c.clean_mask, 40, 40, random);
  if (noise == "mix") add_specks(c.mask, c.clean_mask, 20, 20, random);
  return c;
}

// ---------------------------------------------------------------------------------------------------
// Metrics.
struct Score {
  double mean = 0, p95 = 0, turning = 0;  // turning: ratio to the clean mask's
  int components_wrong = 0;
};

double percentile95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(0.95 * (v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

SegmentDistance segments_of(const std::vector<Polyline>& curves) {
  std::vector<Vec2> a, b;
  for (const Polyline& ring : curves)
    for (std::size_t k = 0; k < ring.size(); ++k) a.push_back(ring[k]), b.push_back(ring[(k + 1) % ring.size()]);
  return SegmentDistance(a, b);
}

double directed_p95(const std::vector<Polyline>& from, const SegmentDistance& to) {
  std::vector<double> d;
  for (const Vec2& p : baselines::sample_curves(from, 0.25)) d.push_back(to(p));
  return percentile95(std::move(d));
}

// Points at equal arc-length steps of about `spacing` along a closed ring (vertices are not kept, so the
// steps are equal whatever the ring's vertex density).
Polyline uniform_resample(const Polyline& ring, double spacing) {
  const std::size_t n = ring.size();
  double length = 0.0;
  for (std::size_t k = 0; k < n; ++k) length += distance(ring[k], ring[(k + 1) % n]);
  const int count = static_cast<int>(std::lround(length / spacing));
  Polyline out;
  if (count < 3) return out;
  const double step = length / count;
  std::size_t k = 0;
  double at = 0.0;  // arc length at ring[k]
  for (int j = 0; j < count; ++j) {
    const double s = j * step;
    while (at + distance(ring[k], ring[(k + 1) % n]) < s && k + 1 < n) at += distance(ring[k], ring[(k + 1) % n]), ++k;
    const Vec2 a = ring[k], b = ring[(k + 1) % n];
    const double l = distance(a, b);
    out.push_back(l > 0 ? a + ((s - at) / l) * (b - a) : a);
  }
  return out;
}

// Sum of |turning angle| of closed rings, resampled every 1 px of arc and smoothed with a Gaussian of sigma 2 px.
double total_turning(const std::vector<Polyline>& curves) {
  constexpr double kSigma = 2.0;
  double total = 0.0;
  for (const Polyline& ring : curves) {
    const Polyline p = uniform_resample(ring, 1.0);
    const int n = static_cast<int>(p.size());
    if (n < 3) continue;
    const int half = std::min(n / 2, static_cast<int>(3 * kSigma));
    std::vector<double> w;
    for (int j = -half; j <= half; ++j) w.push_back(std::exp(-0.5 * j * j / (kSigma * kSigma)));
    Polyline q(n);
    for (int k = 0; k < n; ++k) {
      Vec2 sum{0, 0};
      double wsum = 0;
      for (int j = -half; j <= half; ++j) {
        const double wj = w[j + half];
        sum = sum + wj * p[((k + j) % n + n) % n];
        wsum += wj;
      }
      q[k] = sum / wsum;
    }
    for (int k = 0; k < n; ++k) {
      const Vec2 a = q[k] - q[(k + n - 1) % n], b = q[(k + 1) % n] - q[k];
      if (norm(a) < 1e-12 || norm(b) < 1e-12) continue;
      total += std::abs(std::atan2(cross(a, b), dot(a, b)));
    }
  }
  return total;
}

// Foreground components (8-connected) and holes (4-connected background not touching the border).
std::pair<int, int> topology(const cv::Mat& mask) {
  cv::Mat fg = mask != 0, labels;
  const int foreground = cv::connectedComponents(fg, labels, 8) - 1;
  cv::Mat bg = mask == 0, padded;
  cv::copyMakeBorder(bg, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  const int holes = cv::connectedComponents(padded, labels, 4) - 2;  // minus the label 0 and the outer background
  return {foreground, holes};
}

struct Reference {
  std::vector<Polyline> clean;
  SegmentDistance clean_distance;
  double clean_turning;
  std::pair<int, int> clean_topology;
};

Score score_curves(const std::vector<Polyline>& curves, const cv::Mat& mask, const Reference& ref) {
  Score s;
  if (curves.empty()) {
    s.mean = s.p95 = kMissingPx;
  } else {
    s.mean = std::min(kMissingPx, baselines::curve_distance(curves, ref.clean, 0.25).mean);
    s.p95 = std::min(kMissingPx, std::max(directed_p95(curves, ref.clean_distance),
                                          directed_p95(ref.clean, segments_of(curves))));
  }
  s.turning = total_turning(curves) / ref.clean_turning;
  const auto t = topology(mask);
  s.components_wrong = std::abs(t.first - ref.clean_topology.first) + std::abs(t.second - ref.clean_topology.second);
  return s;
}

Score score_mask(const cv::Mat& mask, const Reference& ref) { return score_curves(mask_boundary(mask), mask, ref); }

// ---------------------------------------------------------------------------------------------------
// One method at one setting: a score per case.
struct Run {
  std::string method, setting;
  std::vector<Score> per_case;
};

struct Summary {
  double mean = 0, p95 = 0, turning = 0;
  int components_wrong = 0, cases_wrong = 0;
};

Summary summarize(const std::vector<Score>& scores, const std::vector<std::size_t>& which) {
  Summary s;
  for (std::size_t k : which) {
    s.mean += scores[k].mean, s.p95 += scores[k].p95, s.turning += scores[k].turning;
    s.components_wrong += scores[k].components_wrong;
    s.cases_wrong += scores[k].components_wrong > 0;
  }
  const double n = static_cast<double>(which.size());
  s.mean /= n, s.p95 /= n, s.turning /= n;
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Polyline> contour_curves(const Result& result) {
  std::vector<Polyline> out;
  for (const Contour& c : result.contours) {
    Polyline ring;
    for (const Point2& p : c.points) ring.push_back({p.x, p.y});
    out.push_back(std::move(ring));
  }
  return out;
}

std::string setting_text(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  int shape_count = 9;
  std::vector<std::string> noises = kNoises;
  bool ours_sweep = true;
  bool only_default = false;  // ours at the default (and --polish) only: no paper model, no corners
  std::vector<double> polish_sigmas = {3.0};
  std::vector<double> data_sigmas = {0.0};  // extra rows of ours at these data sigmas (0 = the raw mask)
  std::string write_cases;  // folder: the noisy and clean masks are written there as PNG, then nothing is run
  auto split_list = [](const std::string& list) {
    std::vector<std::string> items;
    for (std::size_t start = 0; start <= list.size();) {
      const std::size_t end = std::min(list.find(',', start), list.size());
      items.push_back(list.substr(start, end - start));
      start = end + 1;
    }
    return items;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--shapes" && i + 1 < argc) {
      shape_count = std::atoi(argv[++i]);
    } else if (arg == "--noise" && i + 1 < argc) {
      noises = split_list(argv[++i]);
    } else if (arg == "--polish" && i + 1 < argc) {
      polish_sigmas.clear();
      for (const std::string& item : split_list(argv[++i])) polish_sigmas.push_back(std::atof(item.c_str()));
    } else if (arg == "--data-sigma" && i + 1 < argc) {
      data_sigmas.clear();
      for (const std::string& item : split_list(argv[++i])) data_sigmas.push_back(std::atof(item.c_str()));
    } else if (arg == "--size" && i + 1 < argc) {
      kImage = std::atoi(argv[++i]);
      if (kImage < 128 || kImage > 4096) {
        std::fprintf(stderr, "bench_accuracy: --size must be in [128, 4096]\n");
        return 2;
      }
    } else if (arg == "--write-cases" && i + 1 < argc) {
      write_cases = argv[++i];
    } else if (arg == "--only-default") {
      only_default = true, ours_sweep = false;
    } else if (arg == "--no-ours-sweep") {
      ours_sweep = false;
    } else {
      std::fprintf(stderr, "usage: bench_accuracy [--shapes N] [--noise radial,zigzag,specks,mix] [--no-ours-sweep] [--polish SIGMA[,SIGMA]] [--write-cases DIR] [--size PX] [--only-default] [--data-sigma SIGMA[,SIGMA]]\n");
      return 2;
    }
  }
  const auto start = std::chrono::steady_clock::now();

  std::vector<Case> cases;
  const std::vector<Shape> all_shapes = shapes();
  for (int s = 0; s < std::min<int>(shape_count, static_cast<int>(all_shapes.size())); ++s)
    for (std::size_t n = 0; n < kNoises.size(); ++n)
      if (std::find(noises.begin(), noises.end(), kNoises[n]) != noises.end())
        cases.push_back(make_case(all_shapes[s], s, kNoises[n], static_cast<int>(n)));
  if (!write_cases.empty()) {  // for running single cases through the CLI
    for (const Case& c : cases) {
      const std::string name = write_cases + "/" + c.shape + "_" + c.noise;
      if (!cv::imwrite(name + ".png", c.mask) || !cv::imwrite(name + ".clean.png", c.clean_mask)) {
        std::fprintf(stderr, "bench_accuracy: cannot write %s.png\n", name.c_str());
        return 1;
      }
    }
    return 0;
  }
  std::vector<Reference> refs;
  for (const Case& c : cases) {
    refs.push_back({c.clean, segments_of(c.clean), 0.0, topology(c.clean_mask)});
    refs.back().clean_turning = total_turning(mask_boundary(c.clean_mask));
  }

  // Every method at every setting, scored on every case.
  std::vector<Run> runs;
  auto run_filter = [&](const std::string& method, const char* format, const std::vector<double>& values,
                        const std::function<cv::Mat(const cv::Mat&, double)>& filter) {
    for (double v : values) {
      Run run{method, setting_text(format, v), {}};
      for (std::size_t k = 0; k < cases.size(); ++k) run.per_case.push_back(score_mask(filter(cases[k].mask, v), refs[k]));
      runs.push_back(std::move(run));
    }
  };
  {
    Run input{"input (nothing done)", "", {}};
    for (std::size_t k = 0; k < cases.size(); ++k) input.per_case.push_back(score_mask(cases[k].mask, refs[k]));
    runs.push_back(std::move(input));
  }
  run_filter("blur + threshold", "sigma %g px", {1, 2, 3, 4, 6, 8},
             [](const cv::Mat& m, double v) { return baselines::blur_threshold(m, v); });
  run_filter("median filter", "window %g px", {3, 5, 9, 13, 17, 25},
             [](const cv::Mat& m, double v) { return baselines::median_filter(m, static_cast<int>(v)); });
  run_filter("open + close", "disk radius %g px", {1, 2, 3, 4, 6},
             [](const cv::Mat& m, double v) { return baselines::open_close(m, static_cast<int>(v)); });
  std::fprintf(stderr, "peers done: %zu cases, %.1f s\n", cases.size(), seconds_since(start));

  // Ours through smooth(), each scored on its mask and on its sub-pixel contours: the default model
  // (TV-L1 + polish), the paper's model (TV-L1 alone), both with corners, a radius sweep of both, and a
  // sweep of the polish's sigma. "ours default" masks feed the post-pass candidate below.
  struct Setting {
    std::string method, text;
    Options options;
  };
  std::vector<Setting> ours;
  const Options defaults;
  auto add = [&](Model model, double radius, bool corners, double polish, double data_sigma) {
    Options o;
    o.model = model;
    o.radius_px = radius;
    o.corners = corners;
    o.polish_px = polish;
    o.data_sigma_px = data_sigma;
    const bool paper = model == Model::Paper;
    const bool is_default = !paper && radius == defaults.radius_px && !corners && polish == defaults.polish_px &&
                            data_sigma == defaults.data_sigma_px;
    std::string text = setting_text("radius %g px", radius) + (corners ? ", corners" : "");
    if (!paper) text += setting_text(", polish %g px", polish);
    if (!paper && data_sigma != defaults.data_sigma_px) text += setting_text(", data sigma %g px", data_sigma);
    if (is_default) text += " (default)";
    ours.push_back({paper ? "ours, paper model" : "ours", text, o});
  };
  const double polish = defaults.polish_px, data_sigma = defaults.data_sigma_px;
  add(Model::Polished, 4.0, false, polish, data_sigma);
  if (!only_default) {
    add(Model::Paper, 4.0, false, 0.0, 0.0);
    add(Model::Polished, 4.0, true, polish, data_sigma);
    add(Model::Paper, 4.0, true, 0.0, 0.0);
  }
  for (double sigma : polish_sigmas)
    if (sigma != polish) add(Model::Polished, 4.0, false, sigma, data_sigma);
  for (double sigma : data_sigmas)
    if (sigma != defaults.data_sigma_px) add(Model::Polished, 4.0, false, polish, sigma);
  if (ours_sweep)
    for (double r : {2.0, 6.0, 8.0, 12.0}) add(Model::Polished, r, false, polish, data_sigma), add(Model::Paper, r, false, 0.0, 0.0);
  std::vector<cv::Mat> default_masks;
  for (const Setting& setting : ours) {
    const auto t0 = std::chrono::steady_clock::now();
    Run on_mask{setting.method + ", mask", setting.text, {}};
    Run on_contour{setting.method + ", sub-pixel contour", setting.text, {}};
    const bool is_default = setting.text.find("(default)") != std::string::npos;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Result result = smooth(cases[k].mask, setting.options);
      on_mask.per_case.push_back(score_mask(result.mask, refs[k]));
      if (is_default) default_masks.push_back(result.mask);
      on_contour.per_case.push_back(score_curves(contour_curves(result), result.mask, refs[k]));
    }
    runs.push_back(std::move(on_mask));
    runs.push_back(std::move(on_contour));
    std::fprintf(stderr, "%s %s: %.1f s\n", setting.method.c_str(), setting.text.c_str(), seconds_since(t0));
  }

  // A cheap two-scale candidate (not level set, a measurement only): ours at the default, then a light
  // Gaussian blur + threshold of its mask.
  for (double sigma : {2.0, 3.0}) {
    Run run{"ours default + blur post-pass", setting_text("sigma %g px", sigma), {}};
    for (std::size_t k = 0; k < cases.size(); ++k)
      run.per_case.push_back(score_mask(baselines::blur_threshold(default_masks[k], sigma), refs[k]));
    runs.push_back(std::move(run));
  }

  std::vector<std::size_t> every(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) every[k] = k;

  // --- every setting, averaged over all cases ---
  std::printf("# bench_accuracy: %zu cases (%d px), averages over all cases\n\n", cases.size(), kImage);
  std::printf("| method | setting | mean px | p95 Hausdorff px | turning / clean | components wrong (cases) |\n");
  std::printf("|---|---|---:|---:|---:|---:|\n");
  for (const Run& run : runs) {
    const Summary s = summarize(run.per_case, every);
    std::printf("| %s | %s | %.2f | %.2f | %.2f | %d (%d) |\n", run.method.c_str(), run.setting.c_str(), s.mean, s.p95,
                s.turning, s.components_wrong, s.cases_wrong);
  }

  // --- each method at its single best setting (lowest mean distance over all cases) ---
  std::map<std::string, const Run*> best;
  std::vector<std::string> order;
  auto consider = [&](const std::string& key, const Run& run) {
    if (!best.count(key)) order.push_back(key), best[key] = &run;
    else if (summarize(run.per_case, every).mean < summarize(best[key]->per_case, every).mean) best[key] = &run;
  };
  for (const Run& run : runs) {
    const bool level_set = run.method.rfind("ours", 0) == 0 && run.method.find("post-pass") == std::string::npos;
    if (!level_set) {
      consider(run.method, run);
    } else if (run.setting.find("corners") != std::string::npos) {
      consider(run.method + " + corners", run);
    } else {
      if (run.setting.find("(default)") != std::string::npos) consider(run.method + ", default", run);
      if (run.setting.find("radius 4 px") != std::string::npos && run.method.find("paper") != std::string::npos)
        consider(run.method + ", radius 4 px", run);
      consider(run.method + ", best single setting", run);
    }
  }
  std::printf("\n## Single best setting per method (lowest mean over all cases), ours also at the default; per noise model: mean px / p95 px\n\n");
  std::printf("| method | setting | mean px | p95 px | turning / clean | comp. wrong (cases) |");
  for (const std::string& n : noises) std::printf(" %s |", n.c_str());
  std::printf("\n|---|---|---:|---:|---:|---:|");
  for (std::size_t n = 0; n < noises.size(); ++n) std::printf("---:|");
  std::printf("\n");
  for (const std::string& key : order) {
    const Run& run = *best[key];
    const Summary s = summarize(run.per_case, every);
    std::printf("| %s | %s | %.2f | %.2f | %.2f | %d (%d) |", key.c_str(), run.setting.c_str(), s.mean, s.p95, s.turning,
                s.components_wrong, s.cases_wrong);
    for (const std::string& n : noises) {
      std::vector<std::size_t> which;
      for (std::size_t k = 0; k < cases.size(); ++k)
        if (cases[k].noise == n) which.push_back(k);
      const Summary sn = summarize(run.per_case, which);
      std::printf(" %.2f / %.2f |", sn.mean, sn.p95);
    }
    std::printf("\n");
  }

  // --- per-case best: each method tuned per case (by mean distance), averaged ---
  std::printf("\n## Per-case best setting (chosen by mean distance per case), averaged over cases\n\n");
  std::printf("| method | mean px | p95 px | turning / clean | comp. wrong (cases) |\n|---|---:|---:|---:|---:|\n");
  std::vector<std::string> methods;
  for (const Run& run : runs)
    if (std::find(methods.begin(), methods.end(), run.method) == methods.end()) methods.push_back(run.method);
  for (const std::string& m : methods) {
    std::vector<Score> chosen;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Score* b = nullptr;
      for (const Run& run : runs)
        if (run.method == m && run.setting.find("corners") == std::string::npos &&
            (!b || run.per_case[k].mean < b->mean))
          b = &run.per_case[k];
      chosen.push_back(*b);
    }
    const Summary s = summarize(chosen, every);
    std::printf("| %s | %.2f | %.2f | %.2f | %d (%d) |\n", m.c_str(), s.mean, s.p95, s.turning, s.components_wrong,
                s.cases_wrong);
  }

  // --- per case: mean px of the peers at their single best setting and ours at the default ---
  std::printf("\n## Per case, mean px (p95 px): peers at their single best setting, ours at the default\n\n| case |");
  for (const std::string& key : order) std::printf(" %s |", key.c_str());
  std::printf("\n|---|");
  for (std::size_t j = 0; j < order.size(); ++j) std::printf("---:|");
  std::printf("\n");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    std::printf("| %s, %s |", cases[k].shape.c_str(), cases[k].noise.c_str());
    for (const std::string& key : order)
      std::printf(" %.2f (%.2f) |", best[key]->per_case[k].mean, best[key]->per_case[k].p95);
    std::printf("\n");
  }
  std::printf("\ntotal %.1f s\n", seconds_since(start));
  return 0;
}
