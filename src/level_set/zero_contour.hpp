#pragma once
#include "level_set/signed_distance.hpp"
#include "mesh/flat_mesh.hpp"

#include <vector>

namespace curvesmooth {

/// Segments of {phi = 0}, one per triangle where phi changes sign (a vertex is inside when
/// phi < 0, so phi = 0 counts as outside). Each segment has the inside on its left in
/// x-right/y-up axes (positive shoelace orientation).
struct ZeroSegments {
  std::vector<Vec2> a, b;
};
ZeroSegments zero_segments(const FlatMesh& mesh, const std::vector<double>& phi);

/// Closed rings bounding {phi < 0}: marching triangles stitched edge to edge, and where the curve
/// meets the rectangle the ring is closed along the rectangle's sides. Outer rings have positive
/// shoelace area, holes negative. Consecutive duplicate points are removed; zero-area rings dropped.
/// The points come translated by `offset`, added before the interpolation step: each crossing is the same
/// bits for phi and -phi, and for two meshes of one grid translated by integers (see crossing()).
std::vector<Polyline> zero_contour(const FlatMesh& mesh, const std::vector<double>& phi, Vec2 offset = {0.0, 0.0});

}  // namespace curvesmooth
