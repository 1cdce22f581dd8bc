#pragma once
#include "mesh/finest_size.hpp"
#include "mesh/flat_mesh.hpp"

#include <cmath>
#include <vector>

namespace curvesmooth {

/// SIZING (SPEC.md section 5): vertices with |phi| < band_factor * h keep half their size h, but
/// never less than the finest size at their point. Pass for phi the distance to the zero level set: the paper's phi is a
/// signed distance (it re-initializes), while the TV-L1 minimizer flattens towards 0 where blobs
/// vanish, and |phi| there would mark large areas with no curve in them. Returns the largest size found in the
/// band before halving (0 when the band is empty), so the caller can tell when all of the band is at the floor.
/// \pre size, phi and point are per vertex.
double halve_sizes_in_band(std::vector<double>& size, const std::vector<double>& phi, double band_factor,
                           const FinestSize& finest, const std::vector<Vec2>& point);

/// MODIFY: H-correction (Borouchaki, Hecht, Frey 1998). Along every edge of length L the size may
/// grow at most linearly, h_j <= h_i + (gradation - 1) * L, so neighbours' sizes differ by at most
/// the gradation factor for edges of about unit normalized length. Sweeps until nothing changes.
void limit_gradation(const FlatMesh& mesh, std::vector<double>& size, double gradation);

/// Edge length measured in units of a size that varies linearly from size_a to size_b along it:
/// L * ln(size_b / size_a) / (size_b - size_a), and L / size_a when the sizes are equal.
double normalized_length(double length, double size_a, double size_b);

/// Whether normalized_length exceeds the threshold. The normalized length lies between length / (larger size) and
/// length / (smaller size): the logarithm is taken only when those bounds straddle the threshold (with a margin far
/// above its rounding, so the answer is the logarithm's).
bool normalized_length_exceeds(double length, double size_a, double size_b, double threshold);

/// The vertices an equilateral mesh of size h puts on an area: area * 2 / (sqrt(3) h^2). The vertex budget's
/// estimate (SPEC.md section 5) sums it over the vertices' dual areas.
inline double equilateral_vertices(double area, double h) { return area * 2.0 / (std::sqrt(3.0) * h * h); }

}  // namespace curvesmooth
