#include "model/polish.hpp"

#include "geometry/point_grid.hpp"
#include "geometry/query_order.hpp"
#include "level_set/flow.hpp"
#include "level_set/signed_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

namespace {

// Whether a triangle whose corners' values differ in sign has a corner at or beyond the reach: then the values
// there are not the exact ones.
bool crossing_beyond_reach(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& before,
                           double reach) {
  for (const TriangleVertices& t : mesh.triangle) {
    const bool negative = phi[t[0]] < 0.0 || phi[t[1]] < 0.0 || phi[t[2]] < 0.0;
    const bool positive = phi[t[0]] > 0.0 || phi[t[1]] > 0.0 || phi[t[2]] > 0.0;
    const bool zero = phi[t[0]] == 0.0 || phi[t[1]] == 0.0 || phi[t[2]] == 0.0;
    if (static_cast<int>(negative) + static_cast<int>(positive) + static_cast<int>(zero) < 2) continue;
    if (before[t[0]] >= reach || before[t[1]] >= reach || before[t[2]] >= reach) return true;
  }
  return false;
}

}  // namespace

void phi_from_rings(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<Polyline>& rings,
                    double max_shift, double width, double height, double side_tolerance, double reach) {
  auto near = [&](double v, double side) { return std::abs(v - side) <= side_tolerance; };
  auto on_one_side = [&](Vec2 p, Vec2 q) {
    return (near(p.x, 0.0) && near(q.x, 0.0)) || (near(p.x, width) && near(q.x, width)) ||
           (near(p.y, 0.0) && near(q.y, 0.0)) || (near(p.y, height) && near(q.y, height));
  };
  std::vector<Vec2> a, b;
  for (const Polyline& ring : rings)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
      if (!on_one_side(p, q)) a.push_back(p), b.push_back(q);
    }
  const SegmentDistance to_curve(a, b);
  if (to_curve.empty()) return;
  const EvenOddRule crossings(rings);
  const double nudge = 2.0 * side_tolerance;
  const std::vector<int> order = query_order(mesh.point);  // the values do not depend on it, only the time
  const int n = mesh.vertex_count();
  const std::vector<double> old_phi = phi;
  reach = std::max(reach, 2.0 * max_shift);  // beyond the reach the clamp must keep the old sign
  const bool finite = std::isfinite(reach);
  for (;;) {
    // The old distance within the reach (the search looks no further), and the new distance within the old one
    // plus max_shift, which is all the clamp reads: the same values as the searches without a bound.
    const std::vector<double> before = distance_to_zero_set_within(mesh, old_phi, std::vector<double>(n, reach), order);
#pragma omp parallel
    {
      // Each thread walks a contiguous range of the order: the last answer bounds the next search, and the last
      // vertex inside the sides gives its winding to the next when that lies in its disk free of the rings.
      int nearest = -1;
      Vec2 last{std::numeric_limits<double>::quiet_NaN(), 0.0};
      double last_distance = 0.0;
      int last_winding = 0;
#pragma omp for schedule(static)
      for (int k = 0; k < n; ++k) {
        const int i = order[k];
        const double old = signed_distance_at(old_phi[i], before[i]);
        if (finite && before[i] >= reach) {
          phi[i] = old;  // reach with the old sign
          continue;
        }
        const Vec2 p = mesh.point[i];
        const double d = to_curve.within(p, before[i] + max_shift, nearest);
        // A vertex on a side lies on the rings' closing pieces, where the crossing rule's half-open test may say
        // either: it is asked just inside the image instead.
        const Vec2 inner{std::clamp(p.x, nudge, width - nudge), std::clamp(p.y, nudge, height - nudge)};
        // (Inside the sides by the nudge, the segment between two vertices stays off the side pieces, which the
        // distance leaves out.)
        const bool interior = inner.x == p.x && inner.y == p.y;
        const int winding = interior && in_free_disk(p, last, last_distance) ? last_winding : crossings.winding(inner);
        if (interior) last = p, last_distance = d, last_winding = winding;
        phi[i] = std::clamp(winding > 0 ? -d : d, old - max_shift, old + max_shift);
      }
    }
    if (!finite || !crossing_beyond_reach(mesh, phi, before, reach)) return;
    reach *= 2.0;
  }
}

std::vector<double> distance_guard(const std::vector<Vec2>& points, const std::vector<Vec2>& centres, double radius) {
  std::vector<double> weight(points.size(), 1.0);
  if (centres.empty() || !(radius > 0.0)) return weight;
  const PointGrid grid(centres, radius);
  const long count = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < count; ++i) {
    double nearest = radius;
    grid.nearest(points[i], &nearest);
    const double ratio = nearest / radius;
    weight[i] = ratio * ratio;
  }
  return weight;
}

}  // namespace curvesmooth
