#include "level_set/flow.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/zero_contour.hpp"

#include <cmath>

namespace curvesmooth {

std::vector<double> distance_to_zero_set(const FlatMesh& mesh, const std::vector<double>& phi) {
  // Exact distance to the piecewise-linear zero level set, the same AABB query as psi0 (SPEC.md
  // section 4).
  const ZeroSegments segments = zero_segments(mesh, phi);
  const SegmentDistance distance(segments.a, segments.b);  // +infinity everywhere when empty
  std::vector<double> d(phi.size());
  const long n = static_cast<long>(phi.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) d[i] = distance(mesh.point[i]);
  return d;
}

void reinitialize(const FlatMesh& mesh, std::vector<double>& phi) {
  // The sign of phi is kept, so the zero level set does not move.
  const std::vector<double> d = distance_to_zero_set(mesh, phi);
  if (!d.empty() && std::isinf(d[0])) return;  // no interface: nothing to measure a distance to
  for (std::size_t i = 0; i < phi.size(); ++i) phi[i] = signed_distance_at(phi[i], d[i]);
}

}  // namespace curvesmooth
