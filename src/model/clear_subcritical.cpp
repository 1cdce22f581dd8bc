#include "model/clear_subcritical.hpp"

#include "geometry/rings.hpp"
#include "geometry/subcritical_rings.hpp"
#include "model/model_settings.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace curvesmooth {

int clear_subcritical_regions(const FlatMesh& mesh, const std::vector<Polyline>& rings, std::vector<double>& phi,
                              double width, double height, const RingCriticalRadius& critical_radius) {
  const SubcriticalSettings& settings = model_settings().subcritical;
  std::vector<std::pair<double, int>> doomed;  // (|area|, ring)
  for (int r = 0; r < static_cast<int>(rings.size()); ++r)
    if (is_subcritical(rings[r], width, height, critical_radius(rings[r]), settings.rule))
      doomed.push_back({std::abs(0.5 * twice_signed_area(rings[r])), r});
  if (doomed.empty()) return 0;

  // Vertices by x, to find those in a ring's bounding box.
  std::vector<int> by_x(mesh.vertex_count());
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int b) { return mesh.point[a].x < mesh.point[b].x; });

  // Smallest first: a ring nested in a larger doomed ring is overwritten by it, so everything inside
  // the outermost one ends with that ring's outside sign.
  std::sort(doomed.begin(), doomed.end());
  for (const auto& [area, r] : doomed) {
    const Polyline& ring = rings[r];
    const double outside = twice_signed_area(ring) > 0 ? 1.0 : -1.0;  // outer rings bound phi < 0
    double x0 = ring[0].x, x1 = x0, y0 = ring[0].y, y1 = y0;
    for (const Vec2& p : ring)
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    auto first = std::lower_bound(by_x.begin(), by_x.end(), x0,
                                  [&](int v, double x) { return mesh.point[v].x < x; });
    for (auto it = first; it != by_x.end() && mesh.point[*it].x <= x1; ++it) {
      const Vec2 p = mesh.point[*it];
      if (p.y < y0 || p.y > y1) continue;
      // phi = 0 on the ring itself goes too, so no point of the cleared curve is left behind.
      if (phi[*it] == 0.0 || point_in_ring(p, ring))
        phi[*it] = outside * std::max(std::abs(phi[*it]), settings.cleared_phi);
    }
  }
  return static_cast<int>(doomed.size());
}

}  // namespace curvesmooth
