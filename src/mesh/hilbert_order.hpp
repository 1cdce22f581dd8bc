#pragma once
#include "mesh/vec2.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace curvesmooth {

/// Position of the point (x, y) of the rectangle [0, width] x [0, height] along a Hilbert curve through its
/// 2^24 x 2^24 cells. Points close along the curve are close in the plane, so arrays in this order keep a vertex's
/// neighbours, and a triangle's corners, near each other in memory.
std::uint64_t hilbert_index(double x, double y, double width, double height);

/// The points' indices in Hilbert order, ties (points within one cell) by (x, y): a canonical order, a function of
/// the points alone.
std::vector<std::size_t> hilbert_order(const std::vector<Vec2>& points, double width, double height);

}  // namespace curvesmooth
