#include "baselines/curve_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth::baselines {

std::vector<Vec2> sample_curves(const std::vector<Polyline>& curves, double spacing) {
  std::vector<Vec2> samples;
  for (const Polyline& ring : curves)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      const int pieces = std::max(1, static_cast<int>(std::ceil(distance(a, b) / spacing)));
      for (int s = 0; s < pieces; ++s) samples.push_back(a + (static_cast<double>(s) / pieces) * (b - a));
    }
  return samples;
}

namespace {

SegmentDistance segments_of(const std::vector<Polyline>& curves) {
  std::vector<Vec2> a, b;
  for (const Polyline& ring : curves)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      a.push_back(ring[k]);
      b.push_back(ring[(k + 1) % ring.size()]);
    }
  return SegmentDistance(a, b);
}

// Mean and max over the samples of `from` (equally spaced up to rounding per segment) of the distance to `to`.
std::pair<double, double> directed(const std::vector<Polyline>& from, const SegmentDistance& to, double spacing) {
  const std::vector<Vec2> samples = sample_curves(from, spacing);
  double sum = 0.0, worst = 0.0;
  for (const Vec2& p : samples) {
    const double d = to(p);
    sum += d;
    worst = std::max(worst, d);
  }
  return {samples.empty() ? 0.0 : sum / samples.size(), worst};
}

}  // namespace

CurveDistance curve_distance(const std::vector<Polyline>& a, const std::vector<Polyline>& b, double spacing) {
  CurveDistance result;
  const bool a_empty = sample_curves(a, spacing).empty(), b_empty = sample_curves(b, spacing).empty();
  if (a_empty && b_empty) return result;
  if (a_empty || b_empty) {
    result.mean = result.hausdorff = std::numeric_limits<double>::infinity();
    return result;
  }
  const auto ab = directed(a, segments_of(b), spacing);
  const auto ba = directed(b, segments_of(a), spacing);
  result.mean = 0.5 * (ab.first + ba.first);
  result.hausdorff = std::max(ab.second, ba.second);
  return result;
}

}  // namespace curvesmooth::baselines
