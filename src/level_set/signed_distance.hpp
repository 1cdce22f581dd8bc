#pragma once
#include "geometry/polyline.hpp"
#include "mesh/vec2.hpp"

#include <memory>
#include <vector>

namespace curvesmooth {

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

/// psi0: signed distance to closed polylines, negative inside (even-odd rule), positive outside.
class SignedDistance {
 public:
  explicit SignedDistance(const std::vector<Polyline>& rings);
  double operator()(Vec2 p) const;
  /// Evaluates at every point (runs in parallel).
  std::vector<double> evaluate(const std::vector<Vec2>& points) const;
  /// Length of the zero set (the rings' total length).
  double length() const { return length_; }

 private:
  SegmentDistance distance_;
  EvenOddRule rule_;
  double length_;
};

}  // namespace curvesmooth
