#include "geometry/polyline.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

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
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Polyline& ring : rings) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
      if (!std::isfinite(a.x) || !std::isfinite(a.y)) throw InvalidInput("curve has a non-finite point");
      if (a.y == b.y) continue;  // horizontal edges never cross a horizontal ray
      const int rising = a.y < b.y ? 1 : -1;
      if (a.y > b.y) std::swap(a, b);
      edge_.push_back({a, b, rising});
      lo = std::min(lo, a.y);
      hi = std::max(hi, b.y);
    }
  }
  if (edge_.empty()) return;
  // About two edges per slab on average keeps both the table and a query small.
  const int slabs = std::max(1, static_cast<int>(edge_.size() / 2));
  y0_ = lo;
  slab_height_ = std::max((hi - lo) / slabs, 1e-300);
  slab_.resize(slabs);
  for (int e = 0; e < static_cast<int>(edge_.size()); ++e) {
    const int first = std::clamp(static_cast<int>((edge_[e].a.y - y0_) / slab_height_), 0, slabs - 1);
    const int last = std::clamp(static_cast<int>((edge_[e].b.y - y0_) / slab_height_), 0, slabs - 1);
    for (int s = first; s <= last; ++s) slab_[s].push_back(e);
  }
}

bool EvenOddRule::inside(Vec2 p) const { return winding(p) % 2 != 0; }

int EvenOddRule::winding(Vec2 p) const {
  if (slab_.empty()) return 0;
  const double position = (p.y - y0_) / slab_height_;
  if (position < 0.0 || position >= static_cast<double>(slab_.size()) + 1.0) return 0;
  const int s = std::min(static_cast<int>(position), static_cast<int>(slab_.size()) - 1);
  int winding = 0;
  for (int e : slab_[s]) {
    const Edge& edge = edge_[e];
    if (p.y < edge.a.y || p.y >= edge.b.y) continue;
    // x of the edge at height p.y; the crossing counts when it lies to the right of p.
    const double t = (p.y - edge.a.y) / (edge.b.y - edge.a.y);
    const double x = edge.a.x + t * (edge.b.x - edge.a.x);
    if (x > p.x) winding += edge.rising;
  }
  return winding;
}

}  // namespace curvesmooth
