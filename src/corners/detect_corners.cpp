#include "corners/corners.hpp"
#include "corners/chord_turns.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

namespace {

struct Line {
  Vec2 point, direction;  // through point, unit direction
};

// Total least squares line through samples [first, last] (indices modulo n).
Line fit_line(const std::vector<Vec2>& p, int first, int last) {
  const int n = static_cast<int>(p.size());
  Vec2 mean;
  int count = 0;
  for (int i = first; i <= last; ++i, ++count) mean = mean + p[((i % n) + n) % n];
  mean = mean / count;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = first; i <= last; ++i) {
    const Vec2 d = p[((i % n) + n) % n] - mean;
    sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // principal axis of the covariance
  return {mean, {std::cos(angle), std::sin(angle)}};
}

}  // namespace

std::vector<Corner> detect_corners(const std::vector<Polyline>& rings, double pixel, double lambda,
                                   const CornerSettings& settings) {
  std::vector<Corner> corners;
  const ChordWindow w = chord_window(pixel, lambda, settings);
  const double step = w.step, window = w.window, threshold = w.threshold;
  const int k = w.k;
  for (const Polyline& ring : rings) {
    const std::vector<Vec2> p = resample_ring(ring, step);
    const int n = static_cast<int>(p.size());
    if (n < 8 * k) continue;  // too short to have straight sides around a corner
    auto at = [&](int i) { return p[((i % n) + n) % n]; };
    const std::vector<double> turn = chord_turns(p, k);
    auto turn_at = [&](int i) { return turn[((i % n) + n) % n]; };
    // Peaks: local maxima of |turn| above the threshold, with the curve straighter two windows away.
    std::vector<int> peak;
    for (int i = 0; i < n; ++i) {
      const double t = std::abs(turn[i]);
      if (t <= threshold) continue;
      bool is_max = true;
      for (int j = 1; j <= k && is_max; ++j)
        if (std::abs(turn_at(i - j)) > t || std::abs(turn_at(i + j)) >= t) is_max = false;
      if (!is_max) continue;
      if (std::abs(turn_at(i - 2 * k)) > 0.5 * t || std::abs(turn_at(i + 2 * k)) > 0.5 * t) continue;
      peak.push_back(i);
    }
    for (std::size_t q = 0; q < peak.size(); ++q) {
      const int i = peak[q];
      const int previous = peak.size() > 1 ? peak[(q + peak.size() - 1) % peak.size()] : i - n;
      const int next = peak.size() > 1 ? peak[(q + 1) % peak.size()] : i + n;
      const int before = ((i - previous) % n + n) % n == 0 ? n : ((i - previous) % n + n) % n;
      const int after = ((next - i) % n + n) % n == 0 ? n : ((next - i) % n + n) % n;
      Corner corner{at(i), turn[i], at(i)};
      // The straight sides: from one window off the peak to half-way to the next corner (at most 6 windows).
      const int reach_before = std::min(before / 2, 7 * k), reach_after = std::min(after / 2, 7 * k);
      if (reach_before >= 2 * k && reach_after >= 2 * k) {
        Line a = fit_line(p, i - reach_before, i - k), b = fit_line(p, i + k, i + reach_after);
        // Orient both lines along the ring, so their angle is the corner's turn.
        if (dot(a.direction, at(i - k) - at(i - reach_before)) < 0) a.direction = -1.0 * a.direction;
        if (dot(b.direction, at(i + reach_after) - at(i + k)) < 0) b.direction = -1.0 * b.direction;
        const double sine = cross(a.direction, b.direction);
        if (std::abs(sine) > std::sin(0.5 * threshold)) {
          // a.point + s a.direction = b.point + u b.direction
          const double s = cross(b.point - a.point, b.direction) / sine;
          const Vec2 tip = a.point + s * a.direction;
          if (distance(tip, at(i)) < 3.0 * window) {
            corner.tip = tip;
            corner.turn = std::atan2(sine, dot(a.direction, b.direction));
          }
        }
      }
      // A bend of a round shape or a bump of noise can turn the chords by more than the threshold over
      // the windows while the sides on either side of it meet at a shallow angle: not a corner.
      if (std::abs(corner.turn) <= threshold) continue;
      corners.push_back(corner);
    }
  }
  return corners;
}

}  // namespace curvesmooth
