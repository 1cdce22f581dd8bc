// libFuzzer target: smooth_contours() on hostile curves: degenerate, duplicate, self-intersecting,
// huge and non-finite points, any image size. curvesmooth::Error is an answer; any other exception,
// a crash or a sanitizer report is a finding (issue 18).
#include <curvesmooth/curvesmooth.hpp>

#include "fuzz_input.hpp"

#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  // Mostly small images, sometimes any size (the pixel budget must answer, never an allocation).
  const bool any_size = in.byte() % 8 == 0;
  const int width = any_size ? in.raw_int() : in.in(1, 32);
  const int height = any_size ? in.raw_int() : in.in(1, 32);
  curvesmooth::Options options;
  options.radius_px = 0.5 + in.byte() / 16.0;
  options.corners = in.byte() % 4 == 0;
  options.mesh = in.byte() % 3 == 0 ? curvesmooth::MeshMode::Uniform : curvesmooth::MeshMode::Adaptive;
  options.max_pixels = 32 * 32;
  const bool raw = in.byte() % 4 == 0;  // raw doubles (NaN, inf, 1e300) or points on a 1/4 px grid
  std::vector<curvesmooth::Ring> rings(in.in(0, 6));
  for (curvesmooth::Ring& ring : rings) {
    const int count = in.in(0, 24);
    for (int k = 0; k < count && in.left() > 0; ++k) {
      if (raw)
        ring.push_back({in.raw_double(), in.raw_double()});
      else
        ring.push_back({in.in(-8, 247) / 4.0, in.in(-8, 247) / 4.0});
    }
  }
  try {
    const curvesmooth::Result result = curvesmooth::smooth_contours(rings, width, height, options);
    curvesmooth::contours_to_json(result.contours, width, height, 3);
  } catch (const curvesmooth::Error&) {
  }
  return 0;
}
