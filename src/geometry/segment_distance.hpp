#pragma once
#include "mesh/vec2.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace curvesmooth {

/// Exact unsigned distance from a point to the nearest of a set of segments, through a uniform grid of cells for
/// searches that start near their answer and a bounding-volume hierarchy for the others, both on flat arrays (2D;
/// CGAL's AABB tree is 3D only in Debian's 5.5 and took three times as long). The value does not depend on the
/// path: it is the minimum over all segments of one formula, since neither prunes within a margin of 1e-9 of the
/// extent above the best value found (the bounds' rounding is about 1e-16 of it).
class SegmentDistance {
 public:
  /// Segments a[k] -> b[k]; degenerate ones (a[k] == b[k]) are skipped.
  SegmentDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

  bool empty() const { return a_.empty(); }
  /// Distance from p to the nearest segment; +infinity when there are no segments. Safe from many threads.
  double operator()(Vec2 p) const {
    int nearest = -1;
    return (*this)(p, nearest);
  }
  /// The same, given in `nearest` a segment to start from (what this call left there for a point close by, or
  /// -1), which bounds the search from the start; `nearest` is then the nearest segment, numbered in the tree's
  /// own order. The distance does not depend on it.
  double operator()(Vec2 p, int& nearest) const { return within(p, std::numeric_limits<double>::infinity(), nearest); }
  /// min(distance, cap): the search looks no farther than cap, for callers that take the minimum with a
  /// distance they know (`nearest` as above, left as it was when nothing lies within cap).
  double within(Vec2 p, double cap, int& nearest) const;

 private:
  struct Node {
    double min_x, min_y, max_x, max_y;  // bounds of the node's segments
    int first;  // a leaf's first segment, an inner node's first child (its second is first + 1)
    int count;  // a leaf's segment count; 0 for an inner node
  };
  void build(const std::vector<Vec2>& centre);
  void build_grid();
  // sqrt(squared) widened by a margin far above the rounding of the formula and of the boxes' and cells' bounds
  // (both about 1e-16 of the coordinates): how far the searches look, so that no segment within it is missed.
  double padded_reach(double squared) const;
  double padded_limit(double squared) const;  // padded_reach squared: what squared bounds are pruned beyond
  // The minimum of `best` (squared) and the squared distances to the segments listed in the cells within
  // sqrt(best) of p: every segment nearer than that crosses one of them.
  double grid_search(Vec2 p, double best, int& nearest) const;

  std::vector<Vec2> a_, b_;  // in the tree's order: each leaf's segments are consecutive
  std::vector<Node> nodes_;
  double margin_ = 0.0;  // 1e-9 of the extent: searches reach this far beyond their radius (rounding)
  // A uniform grid over the segments' bounds, each cell listing the segments that cross it (conservatively). A
  // search whose radius is already small, from the previous answer or the cap, as it is for the ordered queries
  // along a band, reads a few cells instead of descending the tree from its root.
  double grid_x0_ = 0.0, grid_y0_ = 0.0, cell_ = 0.0, cell_inverse_ = 0.0;
  double grid_reach2_ = -1.0;  // the squared search radius up to which the grid answers (-1: no grid)
  int columns_ = 0, rows_ = 0;
  std::vector<int> cell_first_, cell_segment_;  // cell c's segments: cell_segment_[cell_first_[c] .. [c + 1])
  std::vector<Vec2> cell_a_, cell_b_;            // their ends, in the same order (the search reads them in a row)
  std::vector<std::uint64_t> occupied_;         // bit c: cell c lists a segment
};

/// min(distance to the segments, cap[i]) at every point (no cap: the distance), asked in `order` on all threads,
/// each walking a contiguous range of the order so that its last answer bounds the next search. The values do not
/// depend on the order or the threads, only the time: query_order(points) is a fast one.
std::vector<double> distances_within(const SegmentDistance& segments, const std::vector<Vec2>& points,
                                     const std::vector<double>* cap, const std::vector<int>& order);

/// An upper bound of the Hausdorff distance between two sets of segments, a_from[k] -> a_to[k] and b_from[k] ->
/// b_to[k], each given with its SegmentDistance: the largest over either set's segments u -> v of max(d(u), d(v)) +
/// |u - v| / 2, d the distance to the other set (1-Lipschitz, so no point of the segment is farther). Then
/// |dist(p, A) - dist(p, B)| <= the bound at every point p. +infinity when either set is empty.
double hausdorff_bound(const SegmentDistance& to_a, const std::vector<Vec2>& a_from, const std::vector<Vec2>& a_to,
                       const SegmentDistance& to_b, const std::vector<Vec2>& b_from, const std::vector<Vec2>& b_to);

/// Squared distance from p to the segment a -> b (a != b). Inline: the searches call it for every segment they read.
inline double squared_distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 along = b - a, from_a = p - a;
  const double t = dot(from_a, along);
  if (t <= 0.0) return dot(from_a, from_a);
  const double length2 = dot(along, along);
  if (t >= length2) return dot(p - b, p - b);
  // Inside the segment's slab: the distance to its line, |cross|^2 / |along|^2, which loses no digits
  // to a projected point's rounding.
  const double c = cross(along, from_a);
  return c * c / length2;
}

}  // namespace curvesmooth
