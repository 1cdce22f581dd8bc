#include "synthetic/noisy_shapes.hpp"

#include <cmath>
#include <random>

namespace curvesmooth::synthetic {

Polyline circle(Vec2 centre, double r, int points) {
  Polyline ring;
  for (int k = 0; k < points; ++k) {
    const double angle = 2.0 * M_PI * k / points;
    ring.push_back({centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)});
  }
  return ring;
}

Polyline polygon(const std::vector<Vec2>& corners, int points_per_edge) {
  Polyline ring;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % corners.size()];
    for (int s = 0; s < points_per_edge; ++s) ring.push_back(a + (static_cast<double>(s) / points_per_edge) * (b - a));
  }
  return ring;
}

Polyline star(Vec2 centre, double r_outer, double r_inner, int tips, int points_per_edge) {
  std::vector<Vec2> corners;
  for (int k = 0; k < 2 * tips; ++k) {
    const double angle = M_PI * k / tips - M_PI / 2.0;
    const double r = (k % 2 == 0) ? r_outer : r_inner;
    corners.push_back({centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)});
  }
  return polygon(corners, points_per_edge);
}

Polyline radial_noise(const Polyline& clean, Vec2 centre, double amplitude, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Polyline ring;
  for (const Vec2& p : clean) {
    const Vec2 d = p - centre;
    const double length = norm(d);
    const double moved = length + noise(random);
    ring.push_back(length > 0 ? centre + (moved / length) * d : p);
  }
  return ring;
}

}  // namespace curvesmooth::synthetic
