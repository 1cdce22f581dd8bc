#include "level_set/zero_plateaus.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

std::vector<int> zero_plateau_vertices(const FlatMesh& mesh, const std::vector<double>& phi, double slope) {
  std::vector<int> vertex;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const double largest = std::max({std::abs(phi[v[0]]), std::abs(phi[v[1]]), std::abs(phi[v[2]])});
    const Vec2 a = mesh.point[v[0]], b = mesh.point[v[1]], c = mesh.point[v[2]];
    const double longest_squared = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
    // largest <= slope * smallest height, the smallest height being 2 |T| / longest edge
    if (largest * largest * longest_squared <= 4.0 * slope * slope * mesh.area[t] * mesh.area[t])
      vertex.insert(vertex.end(), v.begin(), v.end());
  }
  std::sort(vertex.begin(), vertex.end());
  vertex.erase(std::unique(vertex.begin(), vertex.end()), vertex.end());
  return vertex;
}

}  // namespace curvesmooth
