#pragma once
#include "geometry/polyline.hpp"
#include "mesh/vec2.hpp"

#include <limits>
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

/// psi0: signed distance to closed polylines, negative inside (even-odd rule), positive outside, its magnitude
/// capped at `cap`. The zero level set of the TV-L1 minimizer depends on psi0 only through its sign (SPEC.md
/// section 2, "Far curves"), and a cap at the domain's diameter changes no value at all for a curve that meets
/// the domain; for a curve far outside it, an uncapped psi0 (up to 1e300, or an overflowed NaN) would carry no
/// digit of phi's motion and could overflow the solver's sums.
class SignedDistance {
 public:
  explicit SignedDistance(const std::vector<Polyline>& rings,
                          double cap = std::numeric_limits<double>::infinity());
  double operator()(Vec2 p) const;
  /// Evaluates at every point (runs in parallel).
  std::vector<double> evaluate(const std::vector<Vec2>& points) const;
  /// Length of the zero set (the rings' total length).
  double length() const { return length_; }

 private:
  SegmentDistance distance_;
  EvenOddRule rule_;
  double length_;
  double cap_;
};

}  // namespace curvesmooth
