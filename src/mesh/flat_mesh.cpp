#include "mesh/flat_mesh.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <omp.h>

namespace curvesmooth {

FlatMesh make_flat_mesh(double width, double height, std::vector<Vec2> point,
                        std::vector<TriangleVertices> triangle) {
  FlatMesh mesh;
  mesh.width = width;
  mesh.height = height;
  mesh.point = std::move(point);
  mesh.triangle = std::move(triangle);
  const std::size_t nt = mesh.triangle.size();
  mesh.area.resize(nt);
  mesh.dual_area.assign(mesh.point.size(), 0.0);

  // Areas and orientations on all threads (the first degenerate triangle is named, whatever the threads), then the
  // dual areas summed in triangle order.
  long degenerate = static_cast<long>(nt);
  const long count = static_cast<long>(nt);
#pragma omp parallel for schedule(static) reduction(min : degenerate) if (count > (1 << 15))
  for (long t = 0; t < count; ++t) {
    TriangleVertices& v = mesh.triangle[t];
    double twice_area = cross(mesh.point[v[1]] - mesh.point[v[0]], mesh.point[v[2]] - mesh.point[v[0]]);
    if (twice_area < 0.0) {
      std::swap(v[1], v[2]);
      twice_area = -twice_area;
    }
    if (!(twice_area > 0.0)) degenerate = std::min(degenerate, t);
    mesh.area[t] = 0.5 * twice_area;
  }
  if (degenerate < count) throw SolverError("mesh has a degenerate triangle (" + std::to_string(degenerate) + ")");
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) mesh.dual_area[mesh.triangle[t][k]] += mesh.area[t] / 3.0;

  // The nearest vertex to each corner, the first in index order among equals: one pass, on all threads of a
  // large mesh.
  const Vec2 corners[4] = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  const long n = static_cast<long>(mesh.point.size());
  double best[4];
  long nearest[4];
  for (int c = 0; c < 4; ++c) best[c] = std::numeric_limits<double>::infinity(), nearest[c] = n;
#pragma omp parallel if (n > (1 << 16))
  {
    double my_best[4];
    long my_nearest[4];
    for (int c = 0; c < 4; ++c) my_best[c] = std::numeric_limits<double>::infinity(), my_nearest[c] = n;
#pragma omp for schedule(static) nowait
    for (long i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) {
        const double d = distance(mesh.point[i], corners[c]);
        if (d < my_best[c]) my_best[c] = d, my_nearest[c] = i;
      }
#pragma omp critical(curvesmooth_nearest_corner)
    for (int c = 0; c < 4; ++c)
      if (my_best[c] < best[c] || (my_best[c] == best[c] && my_nearest[c] < nearest[c]))
        best[c] = my_best[c], nearest[c] = my_nearest[c];
  }
  for (int c = 0; c < 4; ++c)
    if (nearest[c] < n) mesh.corner[c] = static_cast<int>(nearest[c]);
  return mesh;
}

double min_angle_degrees(const FlatMesh& mesh) {
  // The least of atan2(|cross|, dot) over the corners, in radians (degrees are a monotone function of it). A
  // corner is measured only when it may be below the least found so far: an acute corner with
  // |cross| > dot tan(least) by a margin far above the rounding of both sides is wider, and an obtuse one is too.
  double least = M_PI;
  const long count = mesh.triangle_count();
#pragma omp parallel
  {
    double mine = M_PI, tangent = std::tan(mine);
#pragma omp for schedule(static) nowait
    for (long t = 0; t < count; ++t) {
      const TriangleVertices& v = mesh.triangle[t];
      for (int k = 0; k < 3; ++k) {
        const Vec2 a = mesh.point[v[(k + 1) % 3]] - mesh.point[v[k]];
        const Vec2 b = mesh.point[v[(k + 2) % 3]] - mesh.point[v[k]];
        const double along = dot(a, b), across = std::abs(cross(a, b));
        if (mine < 0.5 * M_PI && (along <= 0.0 || across > along * tangent * (1.0 + 1e-6))) continue;
        const double angle = std::atan2(across, along);
        if (angle < mine) mine = angle, tangent = std::tan(mine);
      }
    }
#pragma omp critical(curvesmooth_min_angle)
    least = std::min(least, mine);
  }
  return mesh.triangle.empty() ? 180.0 : least * 180.0 / M_PI;
}

std::vector<double> mean_edge_length(const FlatMesh& mesh) {
  // Every interior edge is seen from two triangles and every boundary edge from one; counting
  // each (triangle, edge) pair still gives a mean of edge lengths weighted the same at both ends.
  std::vector<double> sum(mesh.point.size(), 0.0);
  std::vector<int> count(mesh.point.size(), 0);
  for (const TriangleVertices& v : mesh.triangle) {
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      const double length = distance(mesh.point[a], mesh.point[b]);
      sum[a] += length;
      sum[b] += length;
      ++count[a];
      ++count[b];
    }
  }
  for (std::size_t i = 0; i < sum.size(); ++i)
    if (count[i] > 0) sum[i] /= count[i];
  return sum;
}

}  // namespace curvesmooth
