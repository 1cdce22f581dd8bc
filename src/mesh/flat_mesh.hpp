#pragma once
#include "mesh/vec2.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace curvesmooth {

using TriangleVertices = std::array<int, 3>;  // counter-clockwise (positive shoelace area)
using HatGradients = std::array<Vec2, 3>;     // gradient of each vertex's P1 hat function on one triangle

/// Immutable snapshot of a triangulated rectangle [0, width] x [0, height] that the solvers iterate
/// over. Structure of arrays, indexed by vertex or triangle number. No CGAL in here.
struct FlatMesh {
  double width = 0.0;
  double height = 0.0;
  std::vector<Vec2> point;                 // per vertex
  std::vector<TriangleVertices> triangle;  // per triangle
  std::vector<double> area;                // per triangle |T|
  std::vector<HatGradients> grad_hat;      // per triangle
  std::vector<double> dual_area;           // per vertex |C_i| = sum over triangles T at i of |T| / 3
  std::array<int, 4> corner{{-1, -1, -1, -1}};  // vertices at (0,0), (w,0), (w,h), (0,h)

  int vertex_count() const { return static_cast<int>(point.size()); }
  int triangle_count() const { return static_cast<int>(triangle.size()); }
};

/// Fills area, grad_hat, dual_area and corner from point and triangle (triangles are re-oriented
/// counter-clockwise when needed).
/// \throw SolverError on a triangle with non-positive area.
FlatMesh make_flat_mesh(double width, double height, std::vector<Vec2> point,
                        std::vector<TriangleVertices> triangle);

/// Gradient of the P1 interpolant of per-vertex values `f` on triangle t.
template <class Values>
inline Vec2 p1_gradient(const FlatMesh& mesh, int t, const Values& f) {
  const TriangleVertices& v = mesh.triangle[t];
  const HatGradients& g = mesh.grad_hat[t];
  return f[v[0]] * g[0] + f[v[1]] * g[1] + f[v[2]] * g[2];
}

/// Smallest interior angle over all triangles, in degrees.
double min_angle_degrees(const FlatMesh& mesh);

/// Vertex size: mean length of the edges at each vertex (SPEC.md section 5).
std::vector<double> mean_edge_length(const FlatMesh& mesh);

}  // namespace curvesmooth
