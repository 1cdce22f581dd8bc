#pragma once
#include "mesh/cgal_types.hpp"
#include "mesh/flat_mesh.hpp"

#include <cstddef>
#include <vector>

namespace curvesmooth {

/// Near-uniform Delaunay triangulation of [0, width] x [0, height] with edge length about h:
/// staggered rows (near-equilateral triangles) plus points on every side and the four corners,
/// so the convex hull is the rectangle. Each vertex's size is set to h.
Delaunay uniform_triangulation(double width, double height, double h);

/// Numbers the vertices (info().index) and copies the triangulation into flat arrays, in canonical_flat_mesh's order.
FlatMesh flatten(Delaunay& triangulation, double width, double height);

/// The flat mesh of these points and counter-clockwise triangles (indices into `point`) in a canonical order, a
/// function of the mesh alone: vertices along a Hilbert curve (ties, within a cell of 2^-24 of a side, by (x, y)),
/// triangles by their vertex indices, each from its smallest. The same mesh always gives the same floating-point
/// sums, and a vertex's neighbours and triangles are near it in memory (the solver's loops are bound by memory).
/// order[i] is the index in `point` of the mesh's vertex i.
FlatMesh canonical_flat_mesh(double width, double height, const std::vector<Vec2>& point,
                             std::vector<TriangleVertices> triangle, std::vector<std::size_t>& order);

/// Convenience: flatten(uniform_triangulation(width, height, h)).
FlatMesh uniform_flat_mesh(double width, double height, double h);

}  // namespace curvesmooth
