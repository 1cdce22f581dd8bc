#include "level_set/energy.hpp"

#include "level_set/zero_contour.hpp"
#include "uninitialized_vector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <omp.h>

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
  const auto term = [&](int t) {
    const TriangleVertices& v = mesh.triangle[t];
    const double weight = (lambda[v[0]] + lambda[v[1]] + lambda[v[2]]) / 3.0;
    return weight * integral_of_abs_linear(mesh.area[t], phi[v[0]] - psi0[v[0]], phi[v[1]] - psi0[v[1]],
                                           phi[v[2]] - psi0[v[2]]);
  };
  const int triangles = mesh.triangle_count();
  double sum = 0.0;
  if (triangles <= (1 << 14) || omp_in_parallel() || omp_get_max_threads() == 1) {
    for (int t = 0; t < triangles; ++t) sum += term(t);
    return sum;
  }
  // The terms on the team, then summed in triangle order on this thread: the serial sum's bits for every team (the
  // terms cost some 20 ns a triangle, the sum under 1).
  UninitializedVector<double> terms(triangles);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < triangles; ++t) terms[t] = term(t);
  for (const double value : terms) sum += value;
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

namespace {
// |{phi < 0} symmetric-difference {psi0 < 0}| in triangle t, for its corners' values phi and psi0.
double symmetric_difference_area(const FlatMesh& mesh, int t, const std::array<double, 3>& phi,
                                 const std::array<double, 3>& psi0) {
  const bool phi_in = phi[0] < 0 || phi[1] < 0 || phi[2] < 0;
  const bool psi_in = psi0[0] < 0 || psi0[1] < 0 || psi0[2] < 0;
  if (!phi_in && !psi_in) return 0.0;
  ClipPolygon triangle;
  triangle.size = 3;
  for (int k = 0; k < 3; ++k)
    triangle.point[k] = mesh.point[mesh.triangle[t][k]], triangle.f[k] = phi[k], triangle.g[k] = psi0[k];
  const ClipPolygon a = clip_negative(triangle, true);
  const ClipPolygon b = clip_negative(triangle, false);
  const ClipPolygon both = clip_negative(a, false);
  // |A symmetric-difference B| = |A| + |B| - 2 |A and B|
  return std::max(0.0, polygon_area(a) + polygon_area(b) - 2.0 * polygon_area(both));
}

std::array<double, 3> corner_values(const TriangleVertices& v, const std::vector<double>& f) {
  return {f[v[0]], f[v[1]], f[v[2]]};
}
}  // namespace

Energy curve_energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                    const std::vector<double>& lambda) {
  double fidelity = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const double weight = (lambda[v[0]] + lambda[v[1]] + lambda[v[2]]) / 3.0;
    fidelity += weight * symmetric_difference_area(mesh, t, corner_values(v, phi), corner_values(v, psi0));
  }
  return Energy{zero_length(mesh, phi), fidelity};
}

Energy triangle_curve_energy(const FlatMesh& mesh, int t, const std::array<double, 3>& phi,
                             const std::vector<double>& psi0, const std::vector<double>& lambda) {
  const TriangleVertices& v = mesh.triangle[t];
  Energy share;
  // The segment of {phi = 0}: between the crossings on the two edges whose ends are on different sides.
  Vec2 crossing[2];
  int crossings = 0;
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    if ((phi[k] < 0.0) == (phi[j] < 0.0)) continue;
    const Vec2 a = mesh.point[v[k]], b = mesh.point[v[j]];
    crossing[crossings++] = a + (phi[k] / (phi[k] - phi[j])) * (b - a);
  }
  if (crossings == 2) share.length = distance(crossing[0], crossing[1]);
  share.fidelity = (lambda[v[0]] + lambda[v[1]] + lambda[v[2]]) / 3.0 *
                   symmetric_difference_area(mesh, t, phi, corner_values(v, psi0));
  return share;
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
