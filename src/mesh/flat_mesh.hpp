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
  std::vector<double> dual_area;           // per vertex |C_i| = sum over triangles T at i of |T| / 3
  std::array<int, 4> corner{{-1, -1, -1, -1}};  // vertices at (0,0), (w,0), (w,h), (0,h)

  int vertex_count() const { return static_cast<int>(point.size()); }
  int triangle_count() const { return static_cast<int>(triangle.size()); }
};

/// Fills area, dual_area and corner from point and triangle (triangles are re-oriented
/// counter-clockwise when needed).
/// \throw SolverError on a triangle with non-positive area.
FlatMesh make_flat_mesh(double width, double height, std::vector<Vec2> point,
                        std::vector<TriangleVertices> triangle);

/// Twice the area of triangle t times the gradient of its vertex k's hat function: the inward normal of the edge
/// opposite vertex k (edge k+1 -> k+2 turned by +90 degrees), as long as that edge. Read from the points, not stored:
/// the solver's loops are bound by memory, and two points a triangle are mostly in cache where 48 bytes are not.
inline Vec2 turned_opposite_edge(const FlatMesh& mesh, int t, int k) {
  const TriangleVertices& v = mesh.triangle[t];
  const Vec2 edge = mesh.point[v[(k + 2) % 3]] - mesh.point[v[(k + 1) % 3]];
  return Vec2{-edge.y, edge.x};
}

/// The gradients of triangle t's three hat functions.
inline HatGradients hat_gradients(const FlatMesh& mesh, int t) {
  const double twice_area = 2.0 * mesh.area[t];  // exact: area is half of the cross product
  return {turned_opposite_edge(mesh, t, 0) / twice_area, turned_opposite_edge(mesh, t, 1) / twice_area,
          turned_opposite_edge(mesh, t, 2) / twice_area};
}

/// Gradient of the P1 interpolant of per-vertex values `f` on a triangle of vertices v and hat gradients g.
template <class Values>
inline Vec2 p1_gradient(const TriangleVertices& v, const HatGradients& g, const Values& f) {
  return f[v[0]] * g[0] + f[v[1]] * g[1] + f[v[2]] * g[2];
}

/// Gradient of the P1 interpolant of per-vertex values `f` on triangle t.
template <class Values>
inline Vec2 p1_gradient(const FlatMesh& mesh, int t, const Values& f) {
  return p1_gradient(mesh.triangle[t], hat_gradients(mesh, t), f);
}

/// Smallest interior angle over all triangles, in degrees.
double min_angle_degrees(const FlatMesh& mesh);

/// Vertex size: mean length of the edges at each vertex (SPEC.md section 5).
std::vector<double> mean_edge_length(const FlatMesh& mesh);

}  // namespace curvesmooth
