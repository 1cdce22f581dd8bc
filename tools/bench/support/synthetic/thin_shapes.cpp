#include "synthetic/thin_shapes.hpp"

#include "synthetic/noisy_shapes.hpp"
#include "synthetic/shape_union.hpp"

#include <cmath>
#include <functional>
#include <random>

namespace curvesmooth::synthetic {

namespace {

constexpr int kCapPoints = 12;  // per half circle; a 4 px cap then deviates < 0.04 px from its circle

Vec2 unit(Vec2 v) {
  const double l = norm(v);
  return l > 0 ? v / l : Vec2{0, 0};
}

// Points every `spacing` px along the segment a -> b, both ends included.
std::vector<Vec2> segment_points(Vec2 a, Vec2 b, double spacing) {
  const int pieces = std::max(1, static_cast<int>(std::ceil(distance(a, b) / spacing)));
  std::vector<Vec2> out;
  for (int k = 0; k <= pieces; ++k) out.push_back(a + (static_cast<double>(k) / pieces) * (b - a));
  return out;
}

// Half circle of radius r around p from direction `from`, turning clockwise (in x-right, y-down terms: the
// sign of the angle step only has to match the band's walk) to -from; the end points are left out.
void add_cap(Polyline& ring, Vec2 p, Vec2 from, double r) {
  const double a0 = std::atan2(from.y, from.x);
  for (int k = 1; k < kCapPoints; ++k) {
    const double a = a0 - M_PI * k / kCapPoints;
    ring.push_back(p + r * Vec2{std::cos(a), std::sin(a)});
  }
}

}  // namespace

Polyline tapered_band(const std::vector<Vec2>& centreline, double width_start, double width_end, bool cap_start,
                      bool cap_end) {
  const std::size_t n = centreline.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + distance(centreline[k - 1], centreline[k]);
  std::vector<Vec2> normal(n);
  std::vector<double> half(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 t = unit(centreline[std::min(k + 1, n - 1)] - centreline[k == 0 ? 0 : k - 1]);
    normal[k] = {-t.y, t.x};
    half[k] = 0.5 * (width_start + (width_end - width_start) * s[k] / s[n - 1]);
  }
  Polyline ring;
  for (std::size_t k = 0; k < n; ++k) ring.push_back(centreline[k] + half[k] * normal[k]);
  if (cap_end) add_cap(ring, centreline[n - 1], normal[n - 1], half[n - 1]);
  for (std::size_t k = n; k-- > 0;) ring.push_back(centreline[k] - half[k] * normal[k]);
  if (cap_start) add_cap(ring, centreline[0], -1.0 * normal[0], half[0]);
  return ring;
}

std::vector<Polyline> tentacle_disk() {
  const Vec2 c{256, 256};
  std::vector<Polyline> pieces = {circle(c, 70, 440)};
  for (int k = 0; k < 6; ++k) {
    const double a0 = M_PI / 12 + k * M_PI / 3;
    std::vector<Vec2> line;
    // From 4 px inside the disk (its chord then stays inside) to 236 px; the curl grows with the distance.
    for (double r = 66; r <= 236 + 1e-9; r += 1.0) {
      const double u = (r - 66) / 170;
      const double a = a0 + 0.5 * u * u;
      line.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
    }
    pieces.push_back(tapered_band(line, 8.0, 3.0, false, true));
  }
  return union_outline(pieces);
}

std::vector<Polyline> spiral_band() {
  const Vec2 c{256, 256};
  constexpr double kStart = 40, kPitch = 24, kTurns = 7.5;
  std::vector<Vec2> line;
  for (double theta = 0; theta <= 2 * M_PI * kTurns + 1e-9;) {
    const double r = kStart + kPitch * theta / (2 * M_PI);
    line.push_back(c + r * Vec2{std::cos(theta), std::sin(theta)});
    theta += 1.0 / r;  // about 1 px of arc per step
  }
  return {tapered_band(line, 5.0, 5.0, true, true)};
}

std::vector<Polyline> comb() {
  auto box = [](double x0, double y0, double x1, double y1) {
    return Polyline{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  };
  std::vector<Polyline> pieces = {box(76, 120, 436, 150)};
  for (int k = 0; k < 12; ++k) {
    const double x = 96 + k * 320.0 / 11, w = 3 + k % 4;
    pieces.push_back(box(x - w / 2, 148, x + w / 2, 390));  // 2 px into the bar, so the union joins them
  }
  return union_outline(pieces);
}

std::vector<Polyline> vessel_tree() {
  std::vector<Polyline> pieces;
  std::mt19937 random(14);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);  // radians, on each fork's half angle
  std::function<void(Vec2, double, double, double, int)> branch = [&](Vec2 start, double angle, double length,
                                                                      double width, int depth) {
    const Vec2 end = start + length * Vec2{std::cos(angle), std::sin(angle)};
    const bool twig = depth == 3;
    pieces.push_back(tapered_band(segment_points(start, end, 2.0), width, 0.7 * width, false, twig));
    if (twig) return;
    pieces.push_back(circle(end, 0.35 * width, 48));  // a round joint where the two children leave
    const double spread = 0.5 + jitter(random);
    branch(end, angle - spread, 0.72 * length, 0.7 * width, depth + 1);
    branch(end, angle + spread + jitter(random), 0.72 * length, 0.7 * width, depth + 1);
  };
  branch({256, 480}, -M_PI / 2, 130, 12.0, 0);
  return union_outline(pieces);
}

}  // namespace curvesmooth::synthetic
