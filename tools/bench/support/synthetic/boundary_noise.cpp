#include "synthetic/boundary_noise.hpp"

#include "baselines/curve_distance.hpp"

#include <cmath>

namespace curvesmooth::synthetic {

std::vector<Vec2> ring_normals(const Polyline& ring) {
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
  const Polyline ring = baselines::sample_curves({clean}, 2.0);
  const std::vector<Vec2> n = ring_normals(ring);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Polyline out;
  for (std::size_t k = 0; k < ring.size(); ++k) out.push_back(ring[k] + noise(random) * n[k]);
  return out;
}

Polyline zigzag(const Polyline& clean, double amplitude, double period, std::mt19937& random) {
  const Polyline ring = baselines::sample_curves({clean}, 1.0);
  const std::vector<Vec2> n = ring_normals(ring);
  double s = std::uniform_real_distribution<double>(0, period)(random);
  Polyline out;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const double u = std::fmod(s / period, 1.0);
    const double wave = u < 0.5 ? 4 * u - 1 : 3 - 4 * u;  // triangle wave in [-1, 1]
    out.push_back(ring[k] + amplitude * wave * n[k]);
    s += distance(ring[k], ring[(k + 1) % ring.size()]);
  }
  return out;
}

}  // namespace curvesmooth::synthetic
