#include "mesh/finest_size.hpp"

#include "geometry/cell_index.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

FinestSize FinestSize::uniform(double size) {
  FinestSize finest;
  finest.fine = finest.coarse = size;
  return finest;
}

FinestSize FinestSize::two_sizes(double fine, double coarse, const std::vector<Box>& box, double width, double height,
                                 double cell) {
  if (box.empty() || coarse == fine) return uniform(box.empty() ? coarse : fine);
  FinestSize finest;
  finest.fine = fine;
  finest.coarse = coarse;
  finest.cell = cell;
  finest.columns = std::max(1, static_cast<int>(std::ceil(width / cell)));
  finest.rows = std::max(1, static_cast<int>(std::ceil(height / cell)));
  finest.marked.assign(static_cast<std::size_t>(finest.columns) * finest.rows, 0);
  for (const Box& b : box) {
    const int c0 = clamped_cell(b.x0 / cell, finest.columns), c1 = clamped_cell(b.x1 / cell, finest.columns);
    const int r0 = clamped_cell(b.y0 / cell, finest.rows), r1 = clamped_cell(b.y1 / cell, finest.rows);
    for (int r = r0; r <= r1; ++r)
      std::fill(finest.marked.begin() + static_cast<std::size_t>(r) * finest.columns + c0,
                finest.marked.begin() + static_cast<std::size_t>(r) * finest.columns + c1 + 1, std::uint8_t{1});
  }
  return finest;
}

double FinestSize::at(Vec2 p) const {
  if (marked.empty()) return fine;
  const int c = clamped_cell(p.x / cell, columns), r = clamped_cell(p.y / cell, rows);
  return marked[static_cast<std::size_t>(r) * columns + c] ? fine : coarse;
}

FinestSize FinestSize::scaled(double factor) const {
  FinestSize finest = *this;
  finest.fine *= factor;
  finest.coarse *= factor;
  return finest;
}

}  // namespace curvesmooth
