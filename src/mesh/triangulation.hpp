#pragma once
#include "mesh/cgal_types.hpp"
#include "mesh/flat_mesh.hpp"

namespace curvesmooth {

/// Near-uniform Delaunay triangulation of [0, width] x [0, height] with edge length about h:
/// staggered rows (near-equilateral triangles) plus points on every side and the four corners,
/// so the convex hull is the rectangle. Each vertex's size is set to h.
Delaunay uniform_triangulation(double width, double height, double h);

/// Numbers the vertices (info().index) and copies the triangulation into flat arrays.
FlatMesh flatten(Delaunay& triangulation, double width, double height);

/// Convenience: flatten(uniform_triangulation(width, height, h)).
FlatMesh uniform_flat_mesh(double width, double height, double h);

}  // namespace curvesmooth
