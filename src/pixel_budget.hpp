#pragma once
#include <curvesmooth/errors.hpp>
#include <curvesmooth/options.hpp>

#include <string>

namespace curvesmooth {

/// Refuses an image of width x height over options.max_pixels (issue 18: a 30000^2 PNG of 874 KB
/// took 11 GB). The product is never formed before the comparison, so it cannot overflow.
/// \throw InvalidInput naming the size and the budget.
inline void check_pixel_budget(const Options& options, long long width, long long height) {
  if (width > 0 && height > 0 && width > options.max_pixels / height)
    throw InvalidInput("image of " + std::to_string(width) + " x " + std::to_string(height) + " = " +
                       std::to_string(width * height) + " pixels is over the pixel budget max_pixels = " +
                       std::to_string(options.max_pixels));
}

}  // namespace curvesmooth
