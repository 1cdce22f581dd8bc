#include "geometry/rings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

namespace {

// The non-horizontal edges of every ring, bucketed into horizontal rows, so that the edges a
// horizontal ray through y can cross are found without looking at any other ring (issue 18: the
// pairwise test was 75 % of an overlay's time on a checkerboard). Edge k of ring i is the pair
// (ring[k], ring[k - 1]), the order point_in_ring uses, so every crossing is computed bit for bit alike.
class RowIndex {
 public:
  struct Edge {
    std::uint32_t ring, k;
  };

  explicit RowIndex(const std::vector<Polyline>& rings) {
    double total_height = 0.0;
    std::size_t edges = 0;
    y0_ = std::numeric_limits<double>::infinity();
    double y1 = -y0_;
    for (const Polyline& ring : rings)
      for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
        if (ring[k].y == ring[j].y) continue;
        ++edges;
        total_height += std::abs(ring[k].y - ring[j].y);
        y0_ = std::min(y0_, std::min(ring[k].y, ring[j].y));
        y1 = std::max(y1, std::max(ring[k].y, ring[j].y));
      }
    if (edges == 0) return;
    // Rows about as tall as the mean number of edges a horizontal line crosses allows: then each
    // edge sits in a few rows and a row holds a few times that mean, O(edges) entries in all.
    const double span = std::max(y1 - y0_, 1e-300);
    const double crossings = std::max(1.0, total_height / span);
    rows_ = static_cast<std::size_t>(std::clamp(edges / crossings, 1.0, static_cast<double>(edges)));
    row_height_ = span / static_cast<double>(rows_);
    start_.assign(rows_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {  // count, then fill (CSR)
      std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
      for (std::size_t i = 0; i < rings.size(); ++i) {
        const Polyline& ring = rings[i];
        for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
          if (ring[k].y == ring[j].y) continue;
          const std::size_t r0 = row(std::min(ring[k].y, ring[j].y)), r1 = row(std::max(ring[k].y, ring[j].y));
          for (std::size_t r = r0; r <= r1; ++r) {
            if (pass == 0)
              ++start_[r + 1];
            else
              edge_[fill[r]++] = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k)};
          }
        }
      }
      if (pass == 0) {
        for (std::size_t r = 0; r < rows_; ++r) start_[r + 1] += start_[r];
        edge_.resize(start_[rows_]);
      }
    }
  }

  /// Calls visit(edge) for every indexed edge whose y-range may contain y (a superset).
  template <class Visit>
  void for_each_near(double y, Visit visit) const {
    if (rows_ == 0 || !(y >= y0_)) return;  // below every edge (or NaN): no crossing
    const std::size_t r = row(y);
    for (std::size_t e = start_[r]; e < start_[r + 1]; ++e) visit(edge_[e]);
  }

 private:
  std::size_t row(double y) const {
    const double r = std::floor((y - y0_) / row_height_);
    return static_cast<std::size_t>(std::clamp(r, 0.0, static_cast<double>(rows_ - 1)));
  }

  double y0_ = 0.0, row_height_ = 1.0;
  std::size_t rows_ = 0;
  std::vector<std::size_t> start_;
  std::vector<Edge> edge_;
};

}  // namespace

std::vector<Contour> nest_rings(const std::vector<Polyline>& rings, double scale) {
  const std::size_t count = rings.size();
  std::vector<double> area(count);
  for (std::size_t i = 0; i < count; ++i) area[i] = std::abs(twice_signed_area(rings[i]));
  const RowIndex index(rings);
  // Per ring: parity of the current probe's crossings (bit 0) and whether it was touched (bit 1);
  // the touched rings are listed, so each probe costs the edges near it, not the number of rings.
  std::vector<unsigned char> state(count, 0);
  std::vector<std::uint32_t> touched;
  std::vector<Contour> contours(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Rings never cross, so ring i lies inside ring j exactly when any one of its points does;
    // the midpoint of its first edge avoids sharing a vertex with a touching ring. Inside is the
    // even-odd test of point_in_ring, a ray to +x, here over the edges near the probe's row only.
    const Vec2 probe = 0.5 * (rings[i][0] + rings[i][1 % rings[i].size()]);
    index.for_each_near(probe.y, [&](const RowIndex::Edge& edge) {
      if (edge.ring == i || area[edge.ring] <= area[i]) return;
      const Polyline& ring = rings[edge.ring];
      const Vec2& a = ring[edge.k];
      const Vec2& b = ring[edge.k == 0 ? ring.size() - 1 : edge.k - 1];
      if ((a.y > probe.y) == (b.y > probe.y)) return;
      const double x = a.x + (probe.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (!(x > probe.x)) return;
      if (!(state[edge.ring] & 2)) touched.push_back(edge.ring);
      state[edge.ring] = static_cast<unsigned char>((state[edge.ring] ^ 1) | 2);
    });
    int parent = -1;  // the smallest containing ring; among equal areas the first, as a scan in order finds
    for (const std::uint32_t j : touched) {
      const bool better = parent < 0 || area[j] < area[parent] || (area[j] == area[parent] && j < static_cast<std::uint32_t>(parent));
      if ((state[j] & 1) && better) parent = static_cast<int>(j);
      state[j] = 0;
    }
    touched.clear();
    Contour& c = contours[i];
    c.parent = parent;
    c.hole = twice_signed_area(rings[i]) < 0.0;
    c.points = to_ring(rings[i], scale);
  }
  return contours;
}

}  // namespace curvesmooth
