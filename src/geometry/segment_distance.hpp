#pragma once
#include "mesh/vec2.hpp"

#include <limits>
#include <vector>

namespace curvesmooth {

/// Exact unsigned distance from a point to the nearest of a set of segments, through a bounding-volume
/// hierarchy on flat arrays (2D; CGAL's AABB tree is 3D only in Debian's 5.5 and took three times as long).
/// The value does not depend on the tree: it is the minimum over all segments of one formula.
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
  void build(std::vector<Vec2>& centre);

  std::vector<Vec2> a_, b_;  // in the tree's order: each leaf's segments are consecutive
  std::vector<Node> nodes_;
};

/// Squared distance from p to the segment a -> b (a != b).
double squared_distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

}  // namespace curvesmooth
