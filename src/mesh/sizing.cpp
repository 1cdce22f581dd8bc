#include "mesh/sizing.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

double halve_sizes_in_band(std::vector<double>& size, const std::vector<double>& phi, double band_factor,
                           const FinestSize& finest, const std::vector<Vec2>& point) {
  double coarsest = 0.0;
  for (std::size_t i = 0; i < size.size(); ++i) {
    if (std::abs(phi[i]) >= band_factor * size[i]) continue;
    coarsest = std::max(coarsest, size[i]);
    size[i] = std::min(size[i], std::max(0.5 * size[i], finest.at(point[i])));
  }
  return coarsest;
}

void limit_gradation(const FlatMesh& mesh, std::vector<double>& size, double gradation) {
  const double slope = gradation - 1.0;
  // Every edge once, with its length: an interior edge is in two triangles, counter-clockwise in both, so it runs
  // from its smaller end in exactly one; a boundary edge is in one triangle, and lies on a side of the rectangle
  // (both ends on it; no other edge has both ends on one side). In triangle order, with no sort.
  auto on_one_side = [&](Vec2 a, Vec2 b) {
    return (a.x == 0.0 && b.x == 0.0) || (a.y == 0.0 && b.y == 0.0) || (a.x == mesh.width && b.x == mesh.width) ||
           (a.y == mesh.height && b.y == mesh.height);
  };
  std::vector<std::pair<int, int>> edge;
  edge.reserve(3 * mesh.triangle.size() / 2 + mesh.point.size());
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      if (a < b)
        edge.push_back({a, b});
      else if (on_one_side(mesh.point[a], mesh.point[b]))
        edge.push_back({b, a});
    }
  // A triangulated rectangle has V + T - 1 edges (Euler). A mesh that is not one (a triangle oriented against the
  // rest) gets its edges the general way.
  if (edge.size() != mesh.point.size() + mesh.triangle.size() - 1) {
    edge.clear();
    for (const TriangleVertices& v : mesh.triangle)
      for (int k = 0; k < 3; ++k) edge.push_back({std::min(v[k], v[(k + 1) % 3]), std::max(v[k], v[(k + 1) % 3])});
    std::sort(edge.begin(), edge.end());
    edge.erase(std::unique(edge.begin(), edge.end()), edge.end());
  }
  std::vector<double> length(edge.size());
  for (std::size_t e = 0; e < edge.size(); ++e) length[e] = distance(mesh.point[edge[e].first], mesh.point[edge[e].second]);

  // Sweeps in both directions until stable; the bound only guards against a pathological mesh.
  for (int sweep = 0; sweep < 1000; ++sweep) {
    bool changed = false;
    for (std::size_t e = 0; e < edge.size(); ++e) {
      const int i = edge[e].first, j = edge[e].second;
      const double cap_j = size[i] + slope * length[e];
      const double cap_i = size[j] + slope * length[e];
      if (size[j] > cap_j * (1.0 + 1e-12)) size[j] = cap_j, changed = true;
      if (size[i] > cap_i * (1.0 + 1e-12)) size[i] = cap_i, changed = true;
    }
    if (!changed) break;
  }
}

double normalized_length(double length, double size_a, double size_b) {
  if (std::abs(size_b - size_a) <= 1e-9 * (size_a + size_b)) return 2.0 * length / (size_a + size_b);
  return length * std::log(size_b / size_a) / (size_b - size_a);
}

bool normalized_length_exceeds(double length, double size_a, double size_b, double threshold) {
  const double margin = 1.0 + 1e-9;
  if (length > threshold * std::max(size_a, size_b) * margin) return true;
  if (length * margin < threshold * std::min(size_a, size_b)) return false;
  return normalized_length(length, size_a, size_b) > threshold;
}

}  // namespace curvesmooth
