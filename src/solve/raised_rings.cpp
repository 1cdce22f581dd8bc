#include "solve/raised_rings.hpp"

#include <algorithm>

namespace curvesmooth {

RaisedRings raised_rings(const std::vector<Polyline>& rings, const PixelMap& floor, double lambda) {
  RaisedRings raised;
  raised.everywhere = false;
  if (floor.empty()) return raised;  // no floor raises anything
  for (const Polyline& ring : rings) {
    if (ring.empty() || std::none_of(ring.begin(), ring.end(), [&](Vec2 p) { return floor.at(p.x, p.y) > lambda; }))
      continue;
    Box box{ring[0].x, ring[0].y, ring[0].x, ring[0].y};
    for (const Vec2 p : ring)
      box = Box{std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
    raised.box.push_back(box);
    raised.length += ring_length(ring);
  }
  return raised;
}

FinestSize finest_size_for(const RaisedRings& raised, double total_length, double fine_bound, double coarse_bound,
                           double reach, double width, double height) {
  if (raised.everywhere) return FinestSize::uniform(fine_bound);
  // Powers of two within a relative 1e-9: the bounds are read from lambda and the pixel, whose roundings would
  // otherwise put R / 2 a hair under the pixel it equals.
  const double tolerance = 1.0 + 1e-9;
  double lattice_a_coarse = fine_bound;
  while (2.0 * lattice_a_coarse <= coarse_bound * tolerance) lattice_a_coarse *= 2.0;
  double lattice_b_fine = coarse_bound;
  while (lattice_b_fine > fine_bound * tolerance) lattice_b_fine *= 0.5;
  const double other_length = std::max(0.0, total_length - raised.length);
  const double vertices_a = raised.length / fine_bound + other_length / lattice_a_coarse;
  const double vertices_b = raised.length / lattice_b_fine + other_length / coarse_bound;
  std::vector<Box> grown;
  grown.reserve(raised.box.size());
  for (const Box& b : raised.box) grown.push_back(Box{b.x0 - reach, b.y0 - reach, b.x1 + reach, b.y1 + reach});
  const double cell = 0.5 * reach;
  if (vertices_b < vertices_a) return FinestSize::two_sizes(lattice_b_fine, coarse_bound, grown, width, height, cell);
  return FinestSize::two_sizes(fine_bound, lattice_a_coarse, grown, width, height, cell);
}

}  // namespace curvesmooth
