#include "geometry/polyline.hpp"

#include "bucket_table.hpp"
#include "geometry/cell_index.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace curvesmooth {

std::vector<Polyline> scaled(std::vector<Polyline> rings, double factor) {
  for (Polyline& ring : rings)
    for (Vec2& p : ring) p = factor * p;
  return rings;
}

Polyline to_polyline(const Ring& ring, double factor) {
  Polyline out;
  out.reserve(ring.size());
  for (const Point2& p : ring) out.push_back({factor * p.x, factor * p.y});
  return out;
}

Ring to_ring(const Polyline& ring, double factor) {
  Ring out;
  out.reserve(ring.size());
  for (const Vec2& p : ring) out.push_back({factor * p.x, factor * p.y});
  return out;
}

std::vector<Polyline> contour_polylines(const std::vector<Contour>& contours, double factor) {
  std::vector<Polyline> out;
  out.reserve(contours.size());
  for (const Contour& c : contours) out.push_back(to_polyline(c.points, factor));
  return out;
}

double ring_length(const Polyline& ring) {
  double length = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) length += distance(ring[k], ring[(k + 1) % ring.size()]);
  return length;
}

double total_length(const std::vector<Polyline>& rings) {
  double length = 0.0;
  for (const Polyline& ring : rings) length += ring_length(ring);
  return length;
}

EvenOddRule::EvenOddRule(const std::vector<Polyline>& rings) {
  std::vector<Edge> edges;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Polyline& ring : rings) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      if (!std::isfinite(a.x) || !std::isfinite(a.y)) throw InvalidInput("curve has a non-finite point");
      if (a.y == b.y) continue;  // horizontal edges never cross a horizontal ray
      const int rising = a.y < b.y ? 1 : -1;
      if (a.y > b.y) std::swap(a, b);
      // The crossing's x, a.x + t (b.x - a.x) with t in [0, 1], is at most its value at t = 1 or at t = 0:
      // rounding is monotone in each operation.
      const double x_most = std::max(a.x, a.x + 1.0 * (b.x - a.x));
      edges.push_back({a, b, x_most, rising});
      lo = std::min(lo, a.y);
      hi = std::max(hi, b.y);
    }
  }
  if (edges.empty()) return;
  // Slabs as tall as the edges on average, so that an edge is listed in about two: a slab per two edges, as it was,
  // listed each short edge of a fine curve in some twenty thin slabs. At most one slab per two edges; one slab when
  // the extent overflows (inf / inf).
  double mean_height = 0.0;
  for (const Edge& edge : edges) mean_height += edge.b.y - edge.a.y;
  mean_height /= static_cast<double>(edges.size());
  double tall = std::min((hi - lo) / mean_height, static_cast<double>(edges.size() / 2));
  if (!(tall >= 1.0)) tall = 1.0;
  slabs_ = static_cast<int>(tall);
  y0_ = lo;
  slab_height_ = std::max((hi - lo) / slabs_, 1e-300);
  // Each edge copied into the slabs it overlaps.
  BucketTable<Edge> slabs = bucket_table<Edge>(slabs_, static_cast<int>(edges.size()), [&](int e, auto&& add) {
    const Edge& edge = edges[e];
    // Clamped as doubles: an extent that overflows gives inf / inf.
    const int first = clamped_cell((edge.a.y - y0_) / slab_height_, slabs_);
    const int last = clamped_cell((edge.b.y - y0_) / slab_height_, slabs_);
    for (int s = first; s <= last; ++s) add(s, edge);
  });
  slab_first_ = std::move(slabs.first);
  slab_edge_ = std::move(slabs.entries);
  // Ties keep the edge order, so that the table is a function of the rings (the counts do not depend on it).
  for (int s = 0; s < slabs_; ++s)
    std::stable_sort(slab_edge_.begin() + slab_first_[s], slab_edge_.begin() + slab_first_[s + 1],
                     [](const Edge& left, const Edge& right) { return left.x_most > right.x_most; });
}

bool EvenOddRule::inside(Vec2 p) const { return winding(p) % 2 != 0; }

int EvenOddRule::winding(Vec2 p) const {
  if (slabs_ == 0) return 0;
  const double position = (p.y - y0_) / slab_height_;
  if (!(position >= 0.0) || position >= static_cast<double>(slabs_) + 1.0) return 0;  // outside the slabs, or NaN
  const int s = std::min(static_cast<int>(position), slabs_ - 1);
  int winding = 0;
  for (int e = slab_first_[s]; e < slab_first_[s + 1]; ++e) {
    const Edge& edge = slab_edge_[e];
    if (edge.x_most <= p.x) break;  // this edge and the rest cross at or left of p
    if (p.y < edge.a.y || p.y >= edge.b.y) continue;
    // x of the edge at height p.y; the crossing counts when it lies to the right of p.
    const double t = (p.y - edge.a.y) / (edge.b.y - edge.a.y);
    const double x = edge.a.x + t * (edge.b.x - edge.a.x);
    if (x > p.x) winding += edge.rising;
  }
  return winding;
}

}  // namespace curvesmooth
