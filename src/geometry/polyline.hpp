#pragma once
// Closed polylines in normalized or pixel coordinates, and the even-odd rule that says what they enclose.
#include "mesh/vec2.hpp"

#include <curvesmooth/geometry.hpp>

#include <vector>

namespace curvesmooth {

using Polyline = std::vector<Vec2>;  // closed: the edge back() -> front() is implied

/// The rings with every point multiplied by `factor` (pixels to normalized units and back).
std::vector<Polyline> scaled(std::vector<Polyline> rings, double factor);

/// The public API's Ring (Point2, pixels) as a Polyline scaled by `factor`, and back: the one conversion between
/// the two point types.
Polyline to_polyline(const Ring& ring, double factor = 1.0);
Ring to_ring(const Polyline& ring, double factor = 1.0);
/// Every contour's points as a Polyline, in the contours' order.
std::vector<Polyline> contour_polylines(const std::vector<Contour>& contours, double factor = 1.0);

/// Length of a closed polyline, its closing edge included.
double ring_length(const Polyline& ring);

/// Total length of closed polylines, closing edges included.
double total_length(const std::vector<Polyline>& rings);

/// Even-odd inside test against closed polylines, with the segments bucketed into horizontal slabs
/// so a query reads at most the segments of one slab.
class EvenOddRule {
 public:
  explicit EvenOddRule(const std::vector<Polyline>& rings);
  /// True when a ray from p towards +x crosses the rings an odd number of times
  /// (half-open rule y0 <= y < y1, so a ray through a vertex counts once).
  bool inside(Vec2 p) const;
  /// The same crossings counted with their direction: +1 for an edge running towards +y, -1 back. Inside an
  /// outer ring (positive shoelace area) it is 1 and inside its holes 0, so winding > 0 is the union of
  /// rings that overlap, where the even-odd rule would cut their overlap out.
  int winding(Vec2 p) const;

 private:
  struct Edge {
    Vec2 a, b;      // a.y < b.y
    double x_most;  // the largest x the crossing formula can give on the edge, rounding included
    int rising;     // +1 when the ring runs from a to b, -1 when from b to a
  };
  // Slab s's edges (those overlapping its height): slab_edge_[slab_first_[s] .. slab_first_[s + 1]), by
  // decreasing x_most, so that a query stops at the first edge that cannot cross to the right of it.
  std::vector<int> slab_first_;
  std::vector<Edge> slab_edge_;
  int slabs_ = 0;
  double y0_ = 0.0, slab_height_ = 1.0;
};

}  // namespace curvesmooth
