#pragma once
#include "level_set/signed_distance.hpp"

#include <random>

namespace curvesmooth::synthetic {

/// Boundary noise of the accuracy bench (pixel units). Both move points along the ring's normal, so outlines
/// that are not star-shaped do not fold as the paper's radial noise would make them.

/// The ring sampled every 2 px, each sample moved along the normal by uniform [-amplitude, amplitude] px.
Polyline normal_noise(const Polyline& clean, double amplitude, std::mt19937& random);

/// The ring sampled every 1 px, moved along the normal by a triangle wave of `amplitude` px and `period` px of
/// arc, with a random phase.
Polyline zigzag(const Polyline& clean, double amplitude, double period, std::mt19937& random);

/// Unit normal at each point of a closed ring, from its two neighbours (its side depends on the orientation).
std::vector<Vec2> ring_normals(const Polyline& ring);

}  // namespace curvesmooth::synthetic
