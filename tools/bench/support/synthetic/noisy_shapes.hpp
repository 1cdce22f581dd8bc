#pragma once
#include "level_set/signed_distance.hpp"

#include <cstdint>
#include <vector>

namespace curvesmooth::synthetic {

/// Closed polylines of test shapes in normalized units, noise made as the paper made it: each point
/// of the clean curve moved radially (from the shape's centre) by a uniform amount in [-amplitude,
/// amplitude], with a fixed seed so runs repeat.

/// Circle of radius r around (cx, cy), `points` samples.
Polyline circle(Vec2 centre, double r, int points);

/// Regular star with `tips` outer points at radius r_outer and inner points at r_inner.
Polyline star(Vec2 centre, double r_outer, double r_inner, int tips, int points_per_edge);

/// Polygon through the given corners, each edge sampled with `points_per_edge` points.
Polyline polygon(const std::vector<Vec2>& corners, int points_per_edge);

/// Radial perturbation around `centre` with uniform noise in [-amplitude, amplitude].
Polyline radial_noise(const Polyline& clean, Vec2 centre, double amplitude, std::uint32_t seed);

}  // namespace curvesmooth::synthetic
