#pragma once
#include "geometry/polyline.hpp"
#include "mesh/vec2.hpp"

#include <vector>

namespace curvesmooth {

/// Tuning of corner keeping (issue 6; SPEC.md section 5, last paragraph). Lengths are in pixels or
/// in units of the base arc radius 1/lambda (the radius a constant lambda rounds a corner to, SPEC.md
/// section 2), as each name says; the defaults are what Options::corners uses.
struct CornerSettings {
  double angle_deg = 40.0;      // a corner turns the curve's direction by more than this over 2 windows
  double window_px = 10.0;      // the window L (arc length each side of a point) is at least this ...
  double window_radius = 1.5;   // ... and at least this many base arc radii, so a rounded corner fits in it
  double strength = 3.0;        // c in lambda(d) = c / d near a tip (dimensionless, see corner_lambda)
  double tip_floor_px = 1.0;    // lambda(d) stops growing at d = this (pixels)
  double elsewhere = 1.0;       // lambda factor away from corners (the paper lowers it to 2/3; 1 = keep the user's scale)
  double refine_radius = 1.0;   // mesh sizes are halved within this many base arc radii of a tip ...
  double refine_min_px = 4.0;   // ... and at least within this many pixels
};

/// A corner of a curve: the estimated tip (where the two straight sides would meet) and the signed
/// turn of the direction there (radians; > 0 turns left in x-right/y-up axes): the angle between the
/// fitted sides, or the chord turn over the window when the sides are too short to fit.
struct Corner {
  Vec2 tip;
  double turn = 0.0;
  Vec2 peak;  // the point of the curve where its turn peaks (the rounded tip, inside `tip`)
};

/// Corners of closed rings (normalized units). The rings should already be smooth at the scale
/// 1/lambda (the zero level set of a first solve at the base lambda): a point is a corner when the
/// chord directions over a window L before and after it differ by more than settings.angle_deg,
/// while the turn a window further on either side is less than half of it (a corner, not a bend of a
/// round shape). The tip is the intersection of lines fitted to the straight sides next to it, so a
/// corner rounded off by the first solve is still placed at its true tip; when the sides can be fitted,
/// they must meet at more than settings.angle_deg too (a bend of a circle, or a bump a speck left on it,
/// turns the chords sharply while the sides around it stay nearly in line).
/// \param pixel the pixel size (normalized), \param lambda the base lambda (normalized).
std::vector<Corner> detect_corners(const std::vector<Polyline>& rings, double pixel, double lambda,
                                   const CornerSettings& settings = {});

/// The spatially varying lambda of corner keeping, per point:
/// lambda(x) = max(elsewhere * lambda, min(c / d(x), c / d_floor)), d(x) = distance to the nearest tip.
/// Why c / d: cutting a corner of opening theta at depth t saves length ~ t, and costs
/// integral of lambda over the cut ~ c * t * 2 ln(sec(theta/2) + tan(theta/2)), also ~ t, so with
/// c ~ 1 to 3 no cut pays at any depth (theta >= 60 degrees), while noise at distance d from a tip is
/// still smoothed at the scale 2 d / c. Far from tips (d > c / lambda) lambda is the base one.
/// With no corners it is elsewhere * lambda everywhere.
std::vector<double> corner_lambda(const std::vector<Vec2>& points, const std::vector<Corner>& corners, double lambda,
                                  double pixel, const CornerSettings& settings = {});

/// The largest corner lambda (corner_lambda) on a ring's points: the lambda that sets the smallest
/// area the ring may have (geometry/subcritical_rings.hpp). The base lambda without corners.
double ring_lambda(const Polyline& ring, const std::vector<Corner>& corners, double lambda, double pixel,
                   const CornerSettings& settings = {});

/// The samples (every 0.5 px) of the rings where the chords over the corner window turn by more than
/// settings.angle_deg: corners and tips, and also the ends of parts too thin or short for
/// detect_corners to fit sides to (the end of a thin bar turns by 180 degrees within one window).
/// Where the polish should hold off. There is no test of straight sides, so a false one costs only
/// a little smoothing near it.
std::vector<Vec2> sharp_turn_points(const std::vector<Polyline>& rings, double pixel, double lambda,
                                    const CornerSettings& settings = {});

/// Curvature-based refinement at corners: halves `size` (per point) within the refine radius of
/// every tip, never below min_size. Returns how many sizes changed.
int halve_sizes_near_corners(const std::vector<Vec2>& points, std::vector<double>& size,
                             const std::vector<Corner>& corners, double lambda, double pixel, double min_size,
                             const CornerSettings& settings = {});

}  // namespace curvesmooth
