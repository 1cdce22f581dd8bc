#pragma once
#include "front/pixel_map.hpp"
#include "geometry/polyline.hpp"
#include "mesh/finest_size.hpp"

#include <vector>

namespace curvesmooth {

/// The data's rings on which the thin parts' floor (issue 14) raises lambda above the base one, at one of their
/// points at least: each one's bounding box, and their total length (normalized units).
struct RaisedRings {
  bool everywhere = true;  // not read from rings: all of the domain counts as raised (callers without the rings)
  std::vector<Box> box;
  double length = 0.0;
};

/// The rings among `rings` at whose points floor.at() exceeds lambda.
RaisedRings raised_rings(const std::vector<Polyline>& rings, const PixelMap& floor, double lambda);

/// The finest size under two bounds (docs/SPEC.md section 5, "The finest size"): at most fine_bound within `reach`
/// of the raised rings' boxes, at most coarse_bound elsewhere. Of the two lattices that meet both, (fine_bound,
/// fine_bound 2^j) and (coarse_bound 2^-k, coarse_bound) with the largest j and the smallest k, the one that asks for
/// fewer vertices by the rings' lengths over their sizes (total_length: all of the rings'); the first on a tie.
/// \pre fine_bound <= coarse_bound.
FinestSize finest_size_for(const RaisedRings& raised, double total_length, double fine_bound, double coarse_bound,
                           double reach, double width, double height);

}  // namespace curvesmooth
