#pragma once
#include "mesh/cgal_types.hpp"
#include "mesh/vec2.hpp"

#include <functional>
#include <limits>
#include <vector>

namespace curvesmooth {

/// What one refinement did.
struct RefineStats {
  int splits = 0;
  int removals = 0;
  int passes = 0;
  bool over_budget = false;  // stopped: the splits made more than the vertex cap (the triangulation is left half done)
};

/// Where a new vertex's size comes from. Without a field: the mean size of its edge's ends, psi0 unknown (NaN).
/// With one: it is called once per split pass with that pass's new points and gives each one's exact psi0 and
/// its size (the first mesh's grading, solve/first_mesh.cpp).
using SizeField = std::function<void(const std::vector<Vec2>& point, std::vector<double>& psi0, std::vector<double>& size)>;

/// REFINE (SPEC.md section 5) of a Delaunay triangulation of [0, width] x [0, height] to the sizes
/// carried by its vertices (info().size): split edges whose normalized length exceeds sqrt(2) at
/// their midpoint, contract (remove one end of) edges shorter than 1/sqrt(2), in passes until stable
/// (bounded). No point smoothing: measured on the horse sample, Delaunay midpoint insertion alone keeps the
/// minimum angle at 29 degrees, while 1/size-weighted Laplacian smoothing lowered it to 26 and doubled the
/// remeshing time (BENCHMARKS.md). Delaunay insertion and removal do the edge swaps, so the
/// triangulation stays Delaunay (the best minimum angle for its points). Corners never move or go;
/// midpoints of side edges lie on the side exactly, and side vertices are never moved off it.
/// New vertices get their size and psi0 from `field` (see SizeField). The splits stop as soon as the triangulation
/// has more than `vertex_cap` vertices (over_budget: the caller throws the triangulation away).
RefineStats refine_to_sizes(Delaunay& triangulation, double width, double height, const SizeField& field = {},
                            double vertex_cap = std::numeric_limits<double>::infinity(), int max_passes = 16);

/// Fraction of edges whose normalized length lies in [1/sqrt(2), sqrt(2)].
double conforming_edge_fraction(const Delaunay& triangulation);

}  // namespace curvesmooth
