#include "level_set/flow.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/zero_contour.hpp"

#include <cmath>

namespace curvesmooth {

void reinitialize(const FlatMesh& mesh, std::vector<double>& phi) {
  // Exact distance to the piecewise-linear zero level set, the same AABB query as psi0 (SPEC.md
  // section 4); the sign of phi is kept, so the zero level set does not move.
  const ZeroSegments segments = zero_segments(mesh, phi);
  if (segments.a.empty()) return;  // no interface: nothing to measure a distance to
  const SegmentDistance distance(segments.a, segments.b);
  const long n = static_cast<long>(phi.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double d = distance(mesh.point[i]);
    phi[i] = phi[i] < 0.0 ? -d : d;
  }
}

}  // namespace curvesmooth
