#pragma once
#include "mesh/vec2.hpp"

#include <memory>
#include <vector>

namespace curvesmooth {

using Polyline = std::vector<Vec2>;  // closed: the edge back() -> front() is implied

/// Exact unsigned distance to a set of segments, through a CGAL AABB tree
/// (Debian's CGAL 5.5 has the 3D tree only, so the segments live at z = 0).
class SegmentDistance {
 public:
  /// Segments a[k] -> b[k]; degenerate ones are skipped.
  SegmentDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
  ~SegmentDistance();
  SegmentDistance(SegmentDistance&&) noexcept;
  SegmentDistance& operator=(SegmentDistance&&) noexcept;

  bool empty() const;
  /// Distance from p to the nearest segment; +infinity when there are no segments.
  double operator()(Vec2 p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

/// Even-odd inside test against closed polylines, with the segments bucketed into horizontal slabs
/// so a query costs the segments of one slab.
class EvenOddRule {
 public:
  explicit EvenOddRule(const std::vector<Polyline>& rings);
  /// True when a ray from p towards +x crosses the rings an odd number of times
  /// (half-open rule y0 <= y < y1, so a ray through a vertex counts once).
  bool inside(Vec2 p) const;

 private:
  struct Edge {
    Vec2 a, b;  // a.y < b.y
  };
  std::vector<Edge> edge_;
  std::vector<std::vector<int>> slab_;  // edges overlapping each slab
  double y0_ = 0.0, slab_height_ = 1.0;
};

/// psi0: signed distance to closed polylines, negative inside (even-odd rule), positive outside.
class SignedDistance {
 public:
  explicit SignedDistance(const std::vector<Polyline>& rings);
  double operator()(Vec2 p) const;
  /// Evaluates at every point (runs in parallel).
  std::vector<double> evaluate(const std::vector<Vec2>& points) const;

 private:
  SegmentDistance distance_;
  EvenOddRule rule_;
};

}  // namespace curvesmooth
