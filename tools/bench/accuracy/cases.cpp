#include "bench/accuracy/cases.hpp"

#include "bench/accuracy/metrics.hpp"
#include "synthetic/boundary_noise.hpp"
#include "synthetic/noisy_shapes.hpp"
#include "synthetic/silhouette.hpp"
#include "synthetic/specks.hpp"
#include "synthetic/thin_shapes.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace curvesmooth::bench {

namespace {

Polyline rectangle_px(Vec2 centre, double w, double h, double angle) {
  std::vector<Vec2> corners;
  const double c = std::cos(angle), s = std::sin(angle);
  for (Vec2 q : {Vec2{-w / 2, -h / 2}, Vec2{w / 2, -h / 2}, Vec2{w / 2, h / 2}, Vec2{-w / 2, h / 2}})
    corners.push_back({centre.x + c * q.x - s * q.y, centre.y + s * q.x + c * q.y});
  return synthetic::polygon(corners, 1);
}

Polyline reversed(Polyline ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

}  // namespace

std::vector<Shape> make_shapes(int size, const std::string& horse_png) {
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
    all.push_back({"triangle", {synthetic::polygon(corners, 1)}});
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
  all.push_back({"tentacles", synthetic::tentacle_disk(), true});
  all.push_back({"spiral", synthetic::spiral_band(), true});
  all.push_back({"comb", synthetic::comb(), true});
  all.push_back({"vessels", synthetic::vessel_tree(), true});
  const cv::Mat horse = cv::imread(horse_png, cv::IMREAD_GRAYSCALE);
  if (horse.empty()) std::fprintf(stderr, "bench_accuracy: cannot read %s; the horse is left out\n", horse_png.c_str());
  else all.push_back({"horse", synthetic::silhouette_outline(horse, 512, 0.9), true});
  const double scale = size / 512.0;
  for (Shape& shape : all) shape.clean = scaled(std::move(shape.clean), scale);
  return all;
}

const std::vector<std::string>& noise_names() {
  static const std::vector<std::string> names = {"radial", "zigzag", "specks", "mix"};
  return names;
}

std::string NoiseLevel::name() const {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%gx", factor);
  return buffer;
}

Case make_case(const Shape& shape, int shape_index, const std::string& noise, NoiseLevel level, int size) {
  const auto& names = noise_names();
  const int noise_index = static_cast<int>(std::find(names.begin(), names.end(), noise) - names.begin());
  Case c{shape.name, noise, level, shape.thin, shape.clean, rasterize_px(shape.clean, size), {}};
  // Issue 8's seeds at 1x, so its cases stay as they were; other levels offset by 100000 per level.
  const unsigned level_code = level.factor == 1.0 ? 0u : level.factor < 1.0 ? 1u : 2u;
  std::mt19937 random(1000u * static_cast<unsigned>(shape_index + 1) + static_cast<unsigned>(noise_index) +
                      100000u * level_code);
  const double f = level.factor;
  std::vector<Polyline> noisy;
  if (noise == "radial" || noise == "mix") {
    for (const Polyline& ring : shape.clean)
      noisy.push_back(synthetic::normal_noise(ring, (noise == "radial" ? 2.0 : 1.5) * f, random));
  } else if (noise == "zigzag") {
    for (const Polyline& ring : shape.clean) noisy.push_back(synthetic::zigzag(ring, 1.5 * f, 8.0, random));
  }
  c.mask = noisy.empty() ? c.clean_mask.clone() : rasterize_px(noisy, size);
  if (noise == "specks" || noise == "mix") {
    synthetic::SpeckSettings specks;
    specks.specks = specks.pinholes = noise == "specks" ? 40 : 20;
    specks.radius_min = 1.0 * f, specks.radius_max = 3.0 * f;
    if (f >= 2.0) {  // issue 14's heavy specks: clusters of 1 to 3 disks of radius 1 to 4 px, a quarter on the boundary
      specks.radius_min = 1.0, specks.radius_max = 4.0, specks.cluster_max = 3, specks.touching = 0.25;
    }
    synthetic::add_specks(c.mask, c.clean_mask, shape.clean, specks, random);
  }
  return c;
}

}  // namespace curvesmooth::bench
