#include "bench/paper/experiments.hpp"

#include "baselines/curve_distance.hpp"
#include "front/mask_boundary.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <curvesmooth/threshold.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace curvesmooth::bench {

namespace {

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

// Pixel (c, r) is foreground when its centre is inside the curves (even-odd rule), as rasterize() does.
cv::Mat rasterize_curves(const std::vector<Polyline>& curves, int size) {
  const EvenOddRule rule(curves);
  cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c)
      if (rule.inside({(c + 0.5) / size, (r + 0.5) / size})) mask.at<std::uint8_t>(r, c) = 255;
  return mask;
}

}  // namespace

double total_area(const std::vector<Polyline>& curves) {
  double area = 0.0;
  for (const Polyline& ring : curves)
    for (std::size_t k = 0; k < ring.size(); ++k) area += cross(ring[k], ring[(k + 1) % ring.size()]);
  return std::abs(0.5 * area);  // one outer ring per shape here
}

namespace {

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

}  // namespace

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

}  // namespace curvesmooth::bench
