#include "geometry/query_order.hpp"
#include "level_set/flow.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/zero_contour.hpp"

#include <cmath>
#include <limits>

namespace curvesmooth {

namespace {
// min(exact distance to phi's zero set, cap[k]) at each of `points`, asked in `order`; without a cap, +infinity: the
// exact distance.
std::vector<double> zero_set_distance(const FlatMesh& mesh, const std::vector<double>& phi,
                                      const std::vector<Vec2>& points, const std::vector<double>* cap,
                                      const std::vector<int>& order) {
  // Exact distance to the piecewise-linear zero level set, the same segment tree as psi0 (SPEC.md section 4).
  const ZeroSegments segments = zero_segments(mesh, phi);
  return distances_within(SegmentDistance(segments.a, segments.b), points, cap, order);  // +infinity when empty
}
// The same in query_order(points), the order the distances do not depend on, only the time.
std::vector<double> zero_set_distance(const FlatMesh& mesh, const std::vector<double>& phi,
                                      const std::vector<Vec2>& points, const std::vector<double>* cap) {
  return zero_set_distance(mesh, phi, points, cap, query_order(points));
}
}  // namespace

std::vector<double> distance_to_zero_set(const FlatMesh& mesh, const std::vector<double>& phi) {
  return zero_set_distance(mesh, phi, mesh.point, nullptr);
}

std::vector<double> distance_to_zero_set_within(const FlatMesh& mesh, const std::vector<double>& phi,
                                                const std::vector<double>& cap) {
  return zero_set_distance(mesh, phi, mesh.point, &cap);
}

std::vector<double> distance_to_zero_set_within(const FlatMesh& mesh, const std::vector<double>& phi,
                                                const std::vector<double>& cap, const std::vector<int>& order) {
  return zero_set_distance(mesh, phi, mesh.point, &cap, order);
}

std::vector<double> distance_to_zero_set_at(const FlatMesh& mesh, const std::vector<double>& phi,
                                            const std::vector<int>& vertices, const std::vector<double>& cap) {
  std::vector<Vec2> points;
  points.reserve(vertices.size());
  for (int i : vertices) points.push_back(mesh.point[i]);
  return zero_set_distance(mesh, phi, points, &cap);
}

void reinitialize(const FlatMesh& mesh, std::vector<double>& phi) {
  // The sign of phi is kept, so the zero level set does not move.
  const std::vector<double> d = distance_to_zero_set(mesh, phi);
  if (!d.empty() && std::isinf(d[0])) return;  // no interface: nothing to measure a distance to
  for (std::size_t i = 0; i < phi.size(); ++i) phi[i] = signed_distance_at(phi[i], d[i]);
}

}  // namespace curvesmooth
