#pragma once
#include "level_set/signed_distance.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace curvesmooth::bench {

/// A clean shape of the accuracy bench, in pixel units of a `size` px square.
struct Shape {
  std::string name;
  std::vector<Polyline> clean;  // outer rings and holes (even-odd); corners kept exact
  bool thin = false;            // has parts a few px wide (issue 14): its p95 is also reported apart
};

/// The 9 shapes of issue 8, then the thin-part shapes of issue 14 and the horse. The shapes are drawn for
/// 512 px and scaled to `size`. The horse is read from `horse_png` (samples/skimage_horse.png); if it cannot be
/// read it is left out with a note on stderr.
std::vector<Shape> make_shapes(int size, const std::string& horse_png);

/// Noise models, in the order of their seeds.
const std::vector<std::string>& noise_names();  // radial, zigzag, specks, mix

/// One noise level: every amplitude of issue 8's noise models times `factor` (0.5, 1 or 2).
struct NoiseLevel {
  double factor = 1.0;
  std::string name() const;  // "0.5x", "1x", "2x"
};

struct Case {
  std::string shape, noise;
  NoiseLevel level;
  bool thin = false;
  std::vector<Polyline> clean;  // pixel units
  cv::Mat clean_mask, mask;
};

/// The noisy mask of one shape under one noise model at one level, from a fixed seed. At 1x the masks are those
/// the bench made before issue 14 (same seeds, same draws); `shape_index` is the shape's place in make_shapes.
Case make_case(const Shape& shape, int shape_index, const std::string& noise, NoiseLevel level, int size);

}  // namespace curvesmooth::bench
