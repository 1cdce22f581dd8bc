#include "geometry/rings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

double signed_area(const Ring& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point2& a = ring[k];
    const Point2& b = ring[(k + 1) % ring.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return 0.5 * twice;
}

double twice_signed_area(const Polyline& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) twice += cross(ring[k], ring[(k + 1) % ring.size()]);
  return twice;
}

bool point_in_ring(Vec2 p, const Polyline& ring) {
  bool odd = false;
  for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (x > p.x) odd = !odd;
    }
  }
  return odd;
}

std::vector<Contour> nest_rings(const std::vector<Polyline>& rings, double scale) {
  const std::size_t count = rings.size();
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> box(count);
  std::vector<double> area(count);
  for (std::size_t i = 0; i < count; ++i) {
    Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const Vec2& p : rings[i]) {
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
    box[i] = b;
    area[i] = std::abs(twice_signed_area(rings[i]));
  }
  std::vector<Contour> contours(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Rings never cross, so ring i lies inside ring j exactly when any one of its points does;
    // the midpoint of its first edge avoids sharing a vertex with a touching ring.
    const Vec2 probe = 0.5 * (rings[i][0] + rings[i][1 % rings[i].size()]);
    int parent = -1;
    for (std::size_t j = 0; j < count; ++j) {
      if (j == i || area[j] <= area[i]) continue;
      const Box& b = box[j];
      if (probe.x < b.x0 || probe.x > b.x1 || probe.y < b.y0 || probe.y > b.y1) continue;
      if (!point_in_ring(probe, rings[j])) continue;
      if (parent < 0 || area[j] < area[parent]) parent = static_cast<int>(j);
    }
    Contour& c = contours[i];
    c.parent = parent;
    c.hole = twice_signed_area(rings[i]) < 0.0;
    c.points.reserve(rings[i].size());
    for (const Vec2& p : rings[i]) c.points.push_back({p.x * scale, p.y * scale});
  }
  return contours;
}

}  // namespace curvesmooth
