#pragma once
#include "mesh/cgal_types.hpp"

namespace curvesmooth {

/// What one refinement did.
struct RefineStats {
  int splits = 0;
  int removals = 0;
  int passes = 0;
};

/// REFINE (SPEC.md section 5) of a Delaunay triangulation of [0, width] x [0, height] to the sizes
/// carried by its vertices (info().size): split edges whose normalized length exceeds sqrt(2) at
/// their midpoint, contract (remove one end of) edges shorter than 1/sqrt(2), in passes until stable
/// (bounded). No point smoothing: measured on the horse sample, Delaunay midpoint insertion alone keeps the
/// minimum angle at 29 degrees, while 1/size-weighted Laplacian smoothing lowered it to 26 and doubled the
/// remeshing time (BENCHMARKS.md). Delaunay insertion and removal do the edge swaps, so the
/// triangulation stays Delaunay (the best minimum angle for its points). Corners never move or go;
/// midpoints of side edges lie on the side exactly, and side vertices are never moved off it.
/// New vertices get the mean size of their edge's ends and an unknown psi0 (NaN).
RefineStats refine_to_sizes(Delaunay& triangulation, double width, double height, int max_passes = 16);

/// Fraction of edges whose normalized length lies in [1/sqrt(2), sqrt(2)].
double conforming_edge_fraction(const Delaunay& triangulation);

}  // namespace curvesmooth
