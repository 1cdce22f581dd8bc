#pragma once
#include "geometry/polyline.hpp"

#include <vector>

namespace curvesmooth {

/// Area-preserving weighted curve-shortening flow of closed rings (docs/SPEC.md, "The polish"):
///   x_t = w(x) kappa N,   each ring's enclosed signed area kept,
/// for time t in `steps` semi-implicit steps (Dziuk's scheme: lengths from the last step, positions
/// implicit, one cyclic tridiagonal solve per ring and step), then each ring's area given back by a
/// w-weighted move along the area gradient. Curve-shortening flow moves a curve with its curvature, so a
/// wiggle of wavelength L << sqrt(t) is gone and a straight side stays; in the plane it keeps an embedded
/// curve embedded and two disjoint curves disjoint (Grayson; the avoidance principle), so it changes no
/// topology: which parts are kept is the solve's decision alone. `weight` holds w in [0, 1] for every point of
/// every ring, ring after ring (0 holds a point, 1 is the plain flow). Points on the sides of [0, width] x
/// [0, height] (within `side_tolerance`) do not move. Segments shorter than `merge_length` are merged first.
/// A ring of area A would vanish at A / 2 pi (Gauss-Bonnet): it flows for at most lifetime_share of that, so a
/// ring at the flow's own scale is rounded, not collapsed.
/// Lengths normalized; t in length^2 (t = sigma^2 / 2 moves a curve about as far as a Gaussian of sigma). The rings
/// flow on all threads, each on its own: the same bits on any number.
/// \pre weight.size() is the rings' total point count.
std::vector<Polyline> curve_shortening_flow(std::vector<Polyline> rings, const std::vector<double>& weight, double t,
                                            int steps, double width, double height, double side_tolerance,
                                            double merge_length, double lifetime_share = 0.5);

}  // namespace curvesmooth
