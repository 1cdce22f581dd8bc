#include "level_set/energy.hpp"

#include "level_set/zero_contour.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

double integral_of_abs_linear(double area, double f0, double f1, double f2) {
  const double mean = (f0 + f1 + f2) / 3.0;
  // Sort so that at most one vertex is on its own side of zero: the lone one is f[0].
  double f[3] = {f0, f1, f2};
  const int positives = (f0 > 0) + (f1 > 0) + (f2 > 0);
  const int negatives = (f0 < 0) + (f1 < 0) + (f2 < 0);
  if (positives == 0 || negatives == 0) return area * std::abs(mean);
  // Integral of the positive part: with lone vertex value p > 0 and the others q, r <= 0,
  // int f+ = |T| p^3 / (3 (p - q)(p - r)). The negative part follows from int |f| = 2 int f+ - int f.
  if (positives == 1) {
    std::sort(f, f + 3, [](double a, double b) { return a > b; });
    const double positive_part = area * f[0] * f[0] * f[0] / (3.0 * (f[0] - f[1]) * (f[0] - f[2]));
    return 2.0 * positive_part - area * mean;
  }
  std::sort(f, f + 3);  // lone negative vertex first
  const double negative_part = area * f[0] * f[0] * f[0] / (3.0 * (f[0] - f[1]) * (f[0] - f[2]));  // <= 0
  return area * mean - 2.0 * negative_part;
}

double zero_length(const FlatMesh& mesh, const std::vector<double>& phi) {
  const ZeroSegments segments = zero_segments(mesh, phi);
  double length = 0.0;
  for (std::size_t k = 0; k < segments.a.size(); ++k) length += distance(segments.a[k], segments.b[k]);
  return length;
}

namespace {
double fidelity_integral(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                         const std::vector<double>& lambda) {
  double sum = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const double weight = (lambda[v[0]] + lambda[v[1]] + lambda[v[2]]) / 3.0;
    sum += weight * integral_of_abs_linear(mesh.area[t], phi[v[0]] - psi0[v[0]], phi[v[1]] - psi0[v[1]],
                                           phi[v[2]] - psi0[v[2]]);
  }
  return sum;
}
}  // namespace

Energy energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
              const std::vector<double>& lambda) {
  return Energy{zero_length(mesh, phi), fidelity_integral(mesh, phi, psi0, lambda)};
}

namespace {
// A convex polygon carrying the values of two linear functions at its corners.
struct ClipPolygon {
  int size = 0;
  Vec2 point[5];
  double f[5], g[5];
};

// Keeps the part where the selected function (f when use_f, else g) is negative.
ClipPolygon clip_negative(const ClipPolygon& in, bool use_f) {
  ClipPolygon out;
  for (int k = 0; k < in.size; ++k) {
    const int j = (k + 1) % in.size;
    const double a = use_f ? in.f[k] : in.g[k], b = use_f ? in.f[j] : in.g[j];
    if (a < 0.0) {
      out.point[out.size] = in.point[k], out.f[out.size] = in.f[k], out.g[out.size] = in.g[k];
      ++out.size;
    }
    if ((a < 0.0) != (b < 0.0)) {
      const double t = a / (a - b);
      out.point[out.size] = in.point[k] + t * (in.point[j] - in.point[k]);
      out.f[out.size] = in.f[k] + t * (in.f[j] - in.f[k]);
      out.g[out.size] = in.g[k] + t * (in.g[j] - in.g[k]);
      ++out.size;
    }
  }
  return out;
}

double polygon_area(const ClipPolygon& polygon) {
  double twice = 0.0;
  for (int k = 0; k < polygon.size; ++k) twice += cross(polygon.point[k], polygon.point[(k + 1) % polygon.size]);
  return 0.5 * std::abs(twice);
}
}  // namespace

Energy curve_energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                    const std::vector<double>& lambda) {
  double fidelity = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const bool phi_in = phi[v[0]] < 0 || phi[v[1]] < 0 || phi[v[2]] < 0;
    const bool psi_in = psi0[v[0]] < 0 || psi0[v[1]] < 0 || psi0[v[2]] < 0;
    if (!phi_in && !psi_in) continue;
    ClipPolygon triangle;
    triangle.size = 3;
    for (int k = 0; k < 3; ++k)
      triangle.point[k] = mesh.point[v[k]], triangle.f[k] = phi[v[k]], triangle.g[k] = psi0[v[k]];
    const ClipPolygon a = clip_negative(triangle, true);
    const ClipPolygon b = clip_negative(triangle, false);
    const ClipPolygon both = clip_negative(a, false);
    // |A symmetric-difference B| = |A| + |B| - 2 |A and B|
    const double weight = (lambda[v[0]] + lambda[v[1]] + lambda[v[2]]) / 3.0;
    fidelity += weight * std::max(0.0, polygon_area(a) + polygon_area(b) - 2.0 * polygon_area(both));
  }
  return Energy{zero_length(mesh, phi), fidelity};
}

double total_variation_energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                              const std::vector<double>& lambda, double eps) {
  double variation = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Vec2 g = p1_gradient(mesh, t, phi);
    variation += mesh.area[t] * std::sqrt(dot(g, g) + eps);
  }
  // Lumped fidelity, as in both schemes' fidelity term: this is the function they descend.
  double fidelity = 0.0;
  for (int i = 0; i < mesh.vertex_count(); ++i) fidelity += mesh.dual_area[i] * lambda[i] * std::abs(phi[i] - psi0[i]);
  return variation + fidelity;
}

}  // namespace curvesmooth
