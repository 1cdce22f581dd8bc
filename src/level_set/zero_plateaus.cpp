#include "level_set/zero_plateaus.hpp"

#include "level_set/energy.hpp"
#include "union_find.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace curvesmooth {

namespace {
// Whether triangle t's three values are all within slope times its smallest height (2 |T| / longest edge) of 0.
bool flat_at_zero(const FlatMesh& mesh, int t, const std::vector<double>& phi, double slope) {
  const TriangleVertices& v = mesh.triangle[t];
  const double largest = std::max({std::abs(phi[v[0]]), std::abs(phi[v[1]]), std::abs(phi[v[2]])});
  const Vec2 a = mesh.point[v[0]], b = mesh.point[v[1]], c = mesh.point[v[2]];
  const double longest_squared = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
  return largest * largest * longest_squared <= 4.0 * slope * slope * mesh.area[t] * mesh.area[t];
}
}  // namespace

std::vector<int> zero_plateau_vertices(const FlatMesh& mesh, const std::vector<double>& phi, double slope) {
  const long triangles = mesh.triangle_count();
  long flat = 0;  // counted on the team (every solve asks, and almost every answer is none), listed only if any
#pragma omp parallel for schedule(static) reduction(+ : flat) if (triangles > (1 << 15))
  for (long t = 0; t < triangles; ++t) flat += flat_at_zero(mesh, static_cast<int>(t), phi, slope);
  std::vector<int> vertex;
  if (flat == 0) return vertex;
  for (int t = 0; t < triangles; ++t)
    if (flat_at_zero(mesh, t, phi, slope)) vertex.insert(vertex.end(), mesh.triangle[t].begin(), mesh.triangle[t].end());
  std::sort(vertex.begin(), vertex.end());
  vertex.erase(std::unique(vertex.begin(), vertex.end()), vertex.end());
  return vertex;
}

int decide_zero_plateaus(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<double>& psi0,
                         const std::vector<double>& lambda, double slope) {
  const std::vector<int> flat = zero_plateau_vertices(mesh, phi, slope);
  if (flat.empty()) return 0;  // the usual case: one pass over the triangles
  const int n = mesh.vertex_count(), triangles = mesh.triangle_count();
  std::vector<char> on_plateau(n, 0);
  for (int v : flat) on_plateau[v] = 1;
  // The triangles at a plateau's vertices, whose energies change with its side; through them the plateaus join.
  UnionFind sets(n);
  std::vector<int> touched;
  for (int t = 0; t < triangles; ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    int first = -1;
    for (int k = 0; k < 3; ++k)
      if (on_plateau[v[k]]) {
        if (first < 0) first = v[k];
        else sets.join(first, v[k]);
      }
    if (first >= 0) touched.push_back(t);
  }
  std::vector<int> plateau(n, -1);
  int count = 0;
  for (int v : flat) {
    const int root = sets.root(v);
    if (plateau[root] < 0) plateau[root] = count++;
    plateau[v] = plateau[root];
  }
  auto placed = [&](int v, double side) { return on_plateau[v] ? side * std::max(std::abs(phi[v]), 1e-12) : phi[v]; };
  std::vector<double> inside(count, 0.0), outside(count, 0.0);  // each plateau's curve energy on either side
  for (int t : touched) {
    const TriangleVertices& v = mesh.triangle[t];
    const int p = plateau[on_plateau[v[0]] ? v[0] : on_plateau[v[1]] ? v[1] : v[2]];
    inside[p] += triangle_curve_energy(mesh, t, {placed(v[0], -1.0), placed(v[1], -1.0), placed(v[2], -1.0)}, psi0,
                                       lambda).total();
    outside[p] += triangle_curve_energy(mesh, t, {placed(v[0], 1.0), placed(v[1], 1.0), placed(v[2], 1.0)}, psi0,
                                        lambda).total();
  }
  for (int v : flat) phi[v] = placed(v, inside[plateau[v]] < outside[plateau[v]] ? -1.0 : 1.0);
  return count;
}

}  // namespace curvesmooth
