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

double SignedDistance::operator()(Vec2 p, int& nearest) const {
  const double exact = distance_(p, nearest);
  const double d = exact < cap_ ? exact : cap_;  // also a NaN or infinite distance from overflowing coordinates
  return rule_.inside(p) ? -d : d;
}

std::vector<double> SignedDistance::evaluate(const std::vector<Vec2>& points) const {
  std::vector<double> value(points.size());
  const std::vector<int> order = query_order(points);  // the value does not depend on it, only the time
  const long n = static_cast<long>(points.size());
#pragma omp parallel
  {
    int nearest = -1;  // each thread walks a contiguous range of the order: the last answer bounds the next search
#pragma omp for schedule(static)
    for (long k = 0; k < n; ++k) value[order[k]] = (*this)(points[order[k]], nearest);
  }
  return value;
}

}  // namespace curvesmooth
