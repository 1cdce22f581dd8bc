#pragma once
#include "mesh/vec2.hpp"

#include <cstdint>
#include <vector>

namespace curvesmooth {

/// An axis-aligned box, normalized coordinates.
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// The adaptive mesh's finest size at each point (docs/SPEC.md section 5, "The finest size"): `fine` in a region,
/// `coarse` elsewhere, coarse = fine times a power of two, so that both are levels of one lattice (the first mesh's
/// h0 / 2^k). The region is held as cells marked on a grid over the domain: at() is one look-up.
struct FinestSize {
  double fine = 0.0;
  double coarse = 0.0;
  double cell = 0.0;  // the grid's cell side (normalized); 0 when the two sizes are one
  int columns = 0, rows = 0;
  std::vector<std::uint8_t> marked;  // per cell, row-major: 1 = in the region

  /// One size everywhere.
  static FinestSize uniform(double size);

  /// `fine` at every point of the boxes, `coarse` elsewhere, on a grid of cells of side `cell` over [0, width] x
  /// [0, height] (a cell a box touches is in the region: the region holds the boxes, and at most a cell more).
  /// \pre coarse = fine 2^k, k >= 0; cell > 0.
  static FinestSize two_sizes(double fine, double coarse, const std::vector<Box>& box, double width, double height,
                              double cell);

  bool is_uniform() const { return marked.empty(); }

  double at(Vec2 p) const;

  /// Both sizes times `factor` (the same region).
  FinestSize scaled(double factor) const;
};

}  // namespace curvesmooth
