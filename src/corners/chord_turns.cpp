#include "corners/chord_turns.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

ChordWindow chord_window(double pixel, double lambda, const CornerSettings& settings) {
  ChordWindow w;
  w.step = 0.5 * pixel;
  w.window = std::max(settings.window_px * pixel, settings.window_radius / lambda);
  w.k = std::max(2, static_cast<int>(std::lround(w.window / w.step)));
  w.threshold = settings.angle_deg * M_PI / 180.0;
  return w;
}

std::vector<Vec2> resample_ring(const Polyline& ring, double step) {
  std::vector<Vec2> out;
  const std::size_t n = ring.size();
  double length = 0.0;
  for (std::size_t k = 0; k < n; ++k) length += distance(ring[k], ring[(k + 1) % n]);
  const int count = static_cast<int>(std::floor(length / step));
  if (count < 3) return out;
  const double spacing = length / count;
  std::size_t k = 0;
  double start = 0.0;  // arc length at ring[k]
  for (int s = 0; s < count; ++s) {
    const double at = s * spacing;
    while (true) {
      const double edge = distance(ring[k], ring[(k + 1) % n]);
      if (at <= start + edge || k + 1 == n) {
        const double t = edge > 0 ? std::clamp((at - start) / edge, 0.0, 1.0) : 0.0;
        out.push_back(ring[k] + t * (ring[(k + 1) % n] - ring[k]));
        break;
      }
      start += edge;
      ++k;
    }
  }
  return out;
}

std::vector<double> chord_turns(const std::vector<Vec2>& p, int k) {
  const int n = static_cast<int>(p.size());
  auto at = [&](int i) { return p[((i % n) + n) % n]; };
  std::vector<double> turn(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 a = at(i) - at(i - k), b = at(i + k) - at(i);
    turn[i] = std::atan2(cross(a, b), dot(a, b));
  }
  return turn;
}

}  // namespace curvesmooth
