#pragma once
#include <curvesmooth/errors.hpp>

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

}  // namespace curvesmooth
