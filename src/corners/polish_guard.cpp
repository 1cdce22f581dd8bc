#include "corners/chord_turns.hpp"
#include "corners/corners.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

std::vector<Vec2> sharp_turn_points(const std::vector<Polyline>& rings, double pixel, double lambda,
                                    const CornerSettings& settings) {
  std::vector<Vec2> sharp;
  const ChordWindow w = chord_window(pixel, lambda, settings);
  for (const Polyline& ring : rings) {
    const std::vector<Vec2> p = resample_ring(ring, w.step);
    if (static_cast<int>(p.size()) < 2 * w.k + 1) continue;  // shorter than two windows: a blob, no ends
    const std::vector<double> turn = chord_turns(p, w.k);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(turn[i]) > w.threshold) sharp.push_back(p[i]);
  }
  return sharp;
}

}  // namespace curvesmooth
