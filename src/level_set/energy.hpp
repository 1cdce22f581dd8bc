#pragma once
#include "mesh/flat_mesh.hpp"

#include <array>
#include <vector>

namespace curvesmooth {

/// The paper's energy (SPEC.md section 2, eq. 1) split into its two terms.
struct Energy {
  double length = 0.0;    // length of {phi = 0} inside the rectangle
  double fidelity = 0.0;  // integral of lambda * |phi - psi0|
  double total() const { return length + fidelity; }
};

/// E(phi) for P1 phi and psi0. |phi - psi0| is integrated exactly: a triangle where phi - psi0
/// changes sign is split at its zero line. lambda is per vertex; on each triangle it is taken as
/// the mean of its three values (exact when lambda is constant).
Energy energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
              const std::vector<double>& lambda);

/// The energy of the curve alone, which every level set of the flow's minimizer minimizes
/// (Chan-Esedoglu, SPEC.md section 2): length of {phi = 0} + integral over {phi < 0} symmetric-difference
/// {psi0 < 0} of lambda, both sets cut exactly from the P1 functions. Unlike energy(), it does not
/// change when phi is re-initialized, so it compares schemes that re-initialize with ones that don't.
Energy curve_energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                    const std::vector<double>& lambda);

/// Triangle t's share of curve_energy for the corner values `phi` (in the triangle's vertex order): the length of
/// the P1 {phi = 0} in it (phi < 0 inside) and lambda (its corners' mean) times the area of {phi < 0}
/// symmetric-difference {psi0 < 0} in it. Summed over a set of triangles, it compares two choices of phi there.
Energy triangle_curve_energy(const FlatMesh& mesh, int t, const std::array<double, 3>& phi,
                             const std::vector<double>& psi0, const std::vector<double>& lambda);

/// Integral over a triangle of area `area` of |f| for the linear f with vertex values f0, f1, f2.
double integral_of_abs_linear(double area, double f0, double f1, double f2);

/// Length of {phi = 0} (phi < 0 counts as inside, as in zero_contour).
double zero_length(const FlatMesh& mesh, const std::vector<double>& phi);

/// The convex functional the flow actually descends (SPEC.md section 2):
/// sum over T of |T| sqrt(|grad phi|^2 + eps) + sum over i of |C_i| lambda_i |phi_i - psi0_i|
/// (lumped fidelity, as in both schemes).
double total_variation_energy(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                              const std::vector<double>& lambda, double eps);

}  // namespace curvesmooth
