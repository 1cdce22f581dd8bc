#include "model/clear_subcritical.hpp"

#include "bucket_table.hpp"
#include "geometry/cell_index.hpp"
#include "geometry/rings.hpp"
#include "geometry/subcritical_rings.hpp"
#include "model/model_settings.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

int clear_subcritical_regions(const FlatMesh& mesh, const std::vector<Polyline>& rings, std::vector<double>& phi,
                              double width, double height, const RingCriticalRadius& critical_radius) {
  const SubcriticalSettings& settings = model_settings().subcritical;
  std::vector<std::pair<double, int>> doomed;  // (|area|, ring)
  for (int r = 0; r < static_cast<int>(rings.size()); ++r)
    if (is_subcritical(rings[r], width, height, critical_radius(rings[r]), settings.rule))
      doomed.push_back({std::abs(0.5 * twice_signed_area(rings[r])), r});
  if (doomed.empty()) return 0;

  // The vertices bucketed in cells of the domain (about 16 a cell), to find those in a ring's bounding box: one
  // counting pass (sorting 1.8 M vertices by x took 0.1 s). Each vertex's update reads only its own phi, so the
  // order the cells are read in does not change the result.
  const int n = mesh.vertex_count();
  const int side = std::clamp(static_cast<int>(std::sqrt(n / 16.0)), 1, 4096);
  const double cell_x = std::max(width, 1e-300) / side, cell_y = std::max(height, 1e-300) / side;
  auto column_of = [&](double x) { return clamped_cell(x / cell_x, side); };
  auto row_of = [&](double y) { return clamped_cell(y / cell_y, side); };
  const BucketTable<int> cells = bucket_table<int>(
      side * side, n, [&](int i, auto&& add) { add(row_of(mesh.point[i].y) * side + column_of(mesh.point[i].x), i); });
  const std::vector<int>&cell_first = cells.first, &cell_vertex = cells.entries;

  // Smallest first: a ring nested in a larger doomed ring is overwritten by it, so everything inside
  // the outermost one ends with that ring's outside sign.
  std::sort(doomed.begin(), doomed.end());
  for (const auto& [area, r] : doomed) {
    const Polyline& ring = rings[r];
    const double outside = twice_signed_area(ring) > 0 ? 1.0 : -1.0;  // outer rings bound phi < 0
    double x0 = ring[0].x, x1 = x0, y0 = ring[0].y, y1 = y0;
    for (const Vec2& p : ring)
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    for (int row = row_of(y0), last_row = row_of(y1); row <= last_row; ++row)
      for (int column = column_of(x0), last_column = column_of(x1); column <= last_column; ++column)
        for (int e = cell_first[row * side + column]; e < cell_first[row * side + column + 1]; ++e) {
          const int v = cell_vertex[e];
          const Vec2 p = mesh.point[v];
          if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) continue;
          // phi = 0 on the ring itself goes too, so no point of the cleared curve is left behind.
          if (phi[v] == 0.0 || point_in_ring(p, ring)) phi[v] = outside * std::max(std::abs(phi[v]), settings.cleared_phi);
        }
  }
  return static_cast<int>(doomed.size());
}

}  // namespace curvesmooth
