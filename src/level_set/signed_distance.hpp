#pragma once
#include "geometry/polyline.hpp"
#include "geometry/segment_distance.hpp"
#include "mesh/vec2.hpp"

#include <limits>
#include <vector>

namespace curvesmooth {

/// Whether p lies in the disk of `radius` around `centre` that holds no point of a curve (radius: centre's distance
/// to it, or less), by a margin: then the segment from centre to p does not meet the curve, so p is on centre's side
/// of it (the same crossing count and winding number), and both are far enough from it for their counts to be exact.
/// Lengths normalized (the margin is 1e-9 and a millionth of the radius).
bool in_free_disk(Vec2 p, Vec2 centre, double radius);

/// psi0: signed distance to closed polylines, negative inside (even-odd rule), positive outside, its magnitude
/// capped at `cap`. The zero level set of the TV-L1 minimizer depends on psi0 only through its sign (SPEC.md
/// section 2, "Far curves"), and a cap at the domain's diameter changes no value at all for a curve that meets
/// the domain; for a curve far outside it, an uncapped psi0 (up to 1e300, or an overflowed NaN) would carry no
/// digit of phi's motion and could overflow the solver's sums.
class SignedDistance {
 public:
  explicit SignedDistance(const std::vector<Polyline>& rings,
                          double cap = std::numeric_limits<double>::infinity());
  double operator()(Vec2 p) const {
    int nearest = -1;
    return (*this)(p, nearest);
  }
  /// The same, starting the search from a segment near p (SegmentDistance's `nearest`).
  double operator()(Vec2 p, int& nearest) const;
  /// Evaluates at every point (runs in parallel).
  std::vector<double> evaluate(const std::vector<Vec2>& points) const;
  /// Length of the zero set (the rings' total length).
  double length() const { return length_; }

 private:
  double capped_distance(Vec2 p, int& nearest) const;  // min(distance, cap)

  SegmentDistance distance_;
  EvenOddRule rule_;
  double length_;
  double cap_;
};

}  // namespace curvesmooth
