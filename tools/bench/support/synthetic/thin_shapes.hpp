#pragma once
#include "level_set/signed_distance.hpp"

#include <vector>

namespace curvesmooth::synthetic {

/// Clean shapes with thin parts (issue 14), in pixel units of a 512 px square; each is returned as the rings
/// of its outline (outer rings and holes, even-odd rule). Widths are full widths in px.

/// A disk of radius 70 px with six curled tentacles 170 px long, tapering from 8 px to 3 px at a round tip.
std::vector<Polyline> tentacle_disk();

/// An Archimedean spiral band 5 px wide with round ends, 7.5 turns from radius 40 to 220 px (turns 24 px apart).
std::vector<Polyline> spiral_band();

/// A comb: a bar 360 x 30 px with 12 teeth 240 px long, 3, 4, 5 and 6 px wide in turn.
std::vector<Polyline> comb();

/// A branching tree like vessels: a trunk 12 px wide, three levels of forks, each branch 0.72 times as long as its
/// parent and tapering to 0.7 of its start width, so the 8 twigs go from 4 to 3 px; fixed seed for the fork angles.
std::vector<Polyline> vessel_tree();

/// A tapered band along a centreline: full width from `width_start` to `width_end` (linear in arc length),
/// with round caps where asked. One simple polygon while the centreline bends gently (radius > half width).
Polyline tapered_band(const std::vector<Vec2>& centreline, double width_start, double width_end, bool cap_start,
                      bool cap_end);

}  // namespace curvesmooth::synthetic
