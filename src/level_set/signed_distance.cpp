#include "level_set/signed_distance.hpp"

#include "geometry/query_order.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

namespace {
SegmentDistance ring_segments(const std::vector<Polyline>& rings) {
  std::vector<Vec2> a, b;
  for (const Polyline& ring : rings) {
    if (ring.size() < 3) throw InvalidInput("a closed curve needs at least 3 points, got " + std::to_string(ring.size()));
    for (std::size_t k = 0; k < ring.size(); ++k) {
      a.push_back(ring[k]);
      b.push_back(ring[(k + 1) % ring.size()]);
    }
  }
  return SegmentDistance(a, b);
}
}  // namespace

SignedDistance::SignedDistance(const std::vector<Polyline>& rings, double cap)
    : distance_(ring_segments(rings)), rule_(rings), length_(total_length(rings)), cap_(cap) {}

double SignedDistance::capped_distance(Vec2 p, int& nearest) const {
  const double exact = distance_(p, nearest);
  return exact < cap_ ? exact : cap_;  // also a NaN or infinite distance from overflowing coordinates
}

double SignedDistance::operator()(Vec2 p, int& nearest) const {
  const double d = capped_distance(p, nearest);
  return rule_.inside(p) ? -d : d;
}

bool in_free_disk(Vec2 p, Vec2 centre, double radius) {
  // Both points then lie more than 1e-9 from the curve, far above the rounding of the distances and of the crossing
  // count's intersections (about 1e-16 of the coordinates): the count gives each its true side, the same one.
  const double reach = 0.999999 * radius - 1e-9;
  if (!(reach > 0.0)) return false;  // also a NaN
  const Vec2 step = p - centre;
  return dot(step, step) < reach * reach;
}

std::vector<double> SignedDistance::evaluate(const std::vector<Vec2>& points) const {
  std::vector<double> value(points.size());
  const std::vector<int> order = query_order(points);  // the value does not depend on it, only the time
  const long n = static_cast<long>(points.size());
#pragma omp parallel
  {
    // Each thread walks a contiguous range of the order: the last answer bounds the next search, and the last point
    // gives its side to the next when the next lies in its disk free of the curve (a point of the segment between
    // them would be nearer to the last than its distance), which saves the crossing count.
    int nearest = -1;
    Vec2 last{std::numeric_limits<double>::quiet_NaN(), 0.0};
    double last_value = 0.0;
#pragma omp for schedule(static)
    for (long k = 0; k < n; ++k) {
      const Vec2 p = points[order[k]];
      const double d = capped_distance(p, nearest);
      const bool inside = in_free_disk(p, last, std::abs(last_value)) ? last_value < 0.0 : rule_.inside(p);
      value[order[k]] = last_value = inside ? -d : d;
      last = p;
    }
  }
  return value;
}

}  // namespace curvesmooth
