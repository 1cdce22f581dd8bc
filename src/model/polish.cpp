#include "model/polish.hpp"

#include "geometry/point_grid.hpp"
#include "geometry/query_order.hpp"
#include "level_set/flow.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/zero_contour.hpp"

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
  const ZeroSegments old_set = zero_segments(mesh, old_phi);
  const SegmentDistance to_old(old_set.a, old_set.b);  // the solve's zero set, which the clamp measures from
  // A vertex's winding number, asked just inside the image when it lies on a side (the rings' closing pieces there,
  // where the crossing rule's half-open test may say either). Inside the sides by the nudge, the segment between two
  // vertices stays off the side pieces, which the distance leaves out; so a vertex inside the disk around the last
  // one that is free of the rings (its distance) has the same winding.
  struct WindingCache {
    Vec2 last{std::numeric_limits<double>::quiet_NaN(), 0.0};
    double last_distance = 0.0;
    int last_winding = 0;
  };
  const auto winding_at = [&](Vec2 p, double d, WindingCache& cache) {
    const Vec2 inner{std::clamp(p.x, nudge, width - nudge), std::clamp(p.y, nudge, height - nudge)};
    const bool interior = inner.x == p.x && inner.y == p.y;
    const int winding =
        interior && in_free_disk(p, cache.last, cache.last_distance) ? cache.last_winding : crossings.winding(inner);
    if (interior) cache.last = p, cache.last_distance = d, cache.last_winding = winding;
    return winding;
  };
  // The clamp: the new signed distance (winding, d) within max_shift of the old one.
  const auto clamped = [&](int winding, double d, double old) {
    return std::clamp(winding > 0 ? -d : d, old - max_shift, old + max_shift);
  };
  // Values everywhere: where the clamp provably does not bind, the old distance is not needed. With H a bound of
  // the Hausdorff distance between the solve's zero set and the rings, |d_new - d_old| <= H at every point, so a
  // vertex on the same side of both curves moves by at most H, one between them by d_new + d_old <= 2 d_new + H;
  // at most max_shift (less a margin far above the rounding), phi is the new signed distance, the clamp's own
  // value. Elsewhere (an old phi of exactly 0 included), the old distance as below.
  const double safe_shift = (1.0 - 1e-6) * max_shift;
  if (reach == std::numeric_limits<double>::infinity() && std::isfinite(max_shift)) {
    const double hausdorff = hausdorff_bound(to_curve, a, b, to_old, old_set.a, old_set.b);
    if (hausdorff <= safe_shift) {
#pragma omp parallel
      {
        int nearest = -1, nearest_old = -1;  // each thread walks a contiguous range of the order
        WindingCache cache;
#pragma omp for schedule(static)
        for (int k = 0; k < n; ++k) {
          const int i = order[k];
          const Vec2 p = mesh.point[i];
          const double d = to_curve(p, nearest);
          const int winding = winding_at(p, d, cache);
          const double o = old_phi[i];
          const bool same_side = winding > 0 ? o < 0.0 : o > 0.0;
          const double moved = same_side ? hausdorff : o != 0.0 ? 2.0 * d + hausdorff : max_shift;
          if (moved <= safe_shift) {
            phi[i] = winding > 0 ? -d : d;
            continue;
          }
          const double before = to_old(p, nearest_old);
          const double old = signed_distance_at(o, before);
          const double capped = to_curve.within(p, before + max_shift, nearest);  // as the loop below reads it
          phi[i] = clamped(winding, capped, old);
        }
      }
      return;
    }
  }
  reach = std::max(reach, 2.0 * max_shift);  // beyond the reach the clamp must keep the old sign
  const bool finite = std::isfinite(reach);
  for (;;) {
    // The old distance within the reach (the search looks no further), and the new distance within the old one
    // plus max_shift, which is all the clamp reads: the same values as the searches without a bound.
    const std::vector<double> caps(n, reach);
    const std::vector<double> before = distances_within(to_old, mesh.point, &caps, order);
#pragma omp parallel
    {
      int nearest = -1;  // each thread walks a contiguous range of the order: the last answer bounds the next search
      WindingCache cache;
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
        const int winding = winding_at(p, d, cache);
        phi[i] = clamped(winding, d, old);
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
