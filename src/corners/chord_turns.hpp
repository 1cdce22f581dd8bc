#pragma once
#include "corners/corners.hpp"
#include "geometry/polyline.hpp"

#include <vector>

namespace curvesmooth {

/// The sampling and the window both the corner detector and the polish's guard read the turn over:
/// samples every `step` (0.5 px), chords over `k` samples (the window L of CornerSettings, at least
/// window_px and window_radius / lambda), and the turn above which a point is sharp (radians).
struct ChordWindow {
  double step = 0.0;
  double window = 0.0;  // L, normalized
  int k = 2;
  double threshold = 0.0;
};
ChordWindow chord_window(double pixel, double lambda, const CornerSettings& settings);

/// The closed ring resampled at arc-length spacing about `step` (the last sample is not repeated);
/// empty when the ring is shorter than 3 steps.
std::vector<Vec2> resample_ring(const Polyline& ring, double step);

/// Per sample i of a closed, evenly resampled ring: the signed turn (radians, > 0 to the left) from
/// the chord p[i-k] -> p[i] to the chord p[i] -> p[i+k].
std::vector<double> chord_turns(const std::vector<Vec2>& p, int k);

}  // namespace curvesmooth
