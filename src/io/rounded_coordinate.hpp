#pragma once
#include <curvesmooth/errors.hpp>
#include <curvesmooth/geometry.hpp>

#include <cmath>
#include <string>

namespace curvesmooth {

/// Checks a writer's `precision`: -1 (exact) or 0 to 17 decimals.
/// \throw InvalidInput otherwise, naming the value.
inline void check_precision(int precision) {
  if (precision < -1 || precision > 17)
    throw InvalidInput("precision must be -1 (exact) or 0 to 17 decimals, got " + std::to_string(precision));
}

/// `value` rounded to `precision` decimals (-1: as it is). The JSON writer prints the shortest form that
/// reads back exactly, so a rounded value prints with at most `precision` decimals.
inline double rounded_coordinate(double value, int precision) {
  if (precision < 0) return value;
  const double scale = std::pow(10.0, precision);
  return std::round(value * scale) / scale;
}

/// `ring` with each coordinate rounded to `precision` decimals and without the points that rounding made equal
/// to the one before (cyclically): the marching triangles put points within 1e-5 px of each other where the
/// curve passes by a mesh vertex, and repeated points are zero-length edges, which a reader takes for a
/// self-touching ring.
inline Ring rounded_ring(const Ring& ring, int precision) {
  Ring out;
  out.reserve(ring.size());
  for (const Point2& p : ring) {
    const Point2 q{rounded_coordinate(p.x, precision), rounded_coordinate(p.y, precision)};
    if (out.empty() || q.x != out.back().x || q.y != out.back().y) out.push_back(q);
  }
  while (out.size() > 1 && out.back().x == out.front().x && out.back().y == out.front().y) out.pop_back();
  return out;
}

/// Whether `ring` is still a polygon (3 points or more) once rounded_ring has rounded it.
inline bool polygon_after_rounding(const Ring& ring, int precision) { return rounded_ring(ring, precision).size() >= 3; }

}  // namespace curvesmooth
