#include "mesh/triangulation.hpp"

#include "mesh/hilbert_order.hpp"

#include <curvesmooth/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace curvesmooth {

Delaunay uniform_triangulation(double width, double height, double h) {
  if (!(width > 0.0 && height > 0.0 && h > 0.0))
    throw InvalidInput("uniform mesh needs positive width, height and size, got h = " + std::to_string(h));
  const double row_step = h * std::sqrt(3.0) / 2.0;
  const int rows = std::max(1, static_cast<int>(std::ceil(height / row_step)));
  const int columns = std::max(1, static_cast<int>(std::ceil(width / h)));
  const double dy = height / rows;
  const double dx = width / columns;

  std::vector<std::pair<CgalPoint, VertexInfo>> points;
  points.reserve(static_cast<std::size_t>(rows + 1) * (columns + 2));
  for (int j = 0; j <= rows; ++j) {
    const double y = (j == rows) ? height : j * dy;
    const bool shifted = (j % 2 == 1) && j != 0 && j != rows;
    if (shifted) {
      // Odd rows sit half a step over; they still start and end on the sides.
      points.push_back({CgalPoint(0.0, y), VertexInfo{-1, h, std::numeric_limits<double>::quiet_NaN()}});
      for (int i = 0; i < columns; ++i) points.push_back({CgalPoint((i + 0.5) * dx, y), VertexInfo{-1, h, std::numeric_limits<double>::quiet_NaN()}});
      points.push_back({CgalPoint(width, y), VertexInfo{-1, h, std::numeric_limits<double>::quiet_NaN()}});
    } else {
      for (int i = 0; i <= columns; ++i) {
        const double x = (i == columns) ? width : i * dx;
        points.push_back({CgalPoint(x, y), VertexInfo{-1, h, std::numeric_limits<double>::quiet_NaN()}});
      }
    }
  }
  Delaunay triangulation;
  triangulation.insert(points.begin(), points.end());
  return triangulation;
}

FlatMesh flatten(Delaunay& triangulation, double width, double height) {
  // CGAL's storage order is not a function of the triangulation: the same refinement gave the same triangles in
  // another order on a process's first call. So the arrays get the canonical order.
  std::vector<Delaunay::Vertex_handle> handle;
  std::vector<Vec2> stored;  // in CGAL's storage order
  handle.reserve(triangulation.number_of_vertices());
  stored.reserve(triangulation.number_of_vertices());
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) {
    v->info().index = static_cast<int>(handle.size());
    handle.push_back(v), stored.push_back({v->point().x(), v->point().y()});
  }
  std::vector<TriangleVertices> triangle;
  triangle.reserve(triangulation.number_of_faces());
  for (auto f = triangulation.finite_faces_begin(); f != triangulation.finite_faces_end(); ++f)
    triangle.push_back({f->vertex(0)->info().index, f->vertex(1)->info().index, f->vertex(2)->info().index});
  std::vector<std::size_t> order;
  FlatMesh mesh = canonical_flat_mesh(width, height, stored, std::move(triangle), order);
  for (std::size_t i = 0; i < order.size(); ++i) handle[order[i]]->info().index = static_cast<int>(i);
  return mesh;
}

FlatMesh canonical_flat_mesh(double width, double height, const std::vector<Vec2>& point,
                             std::vector<TriangleVertices> triangle, std::vector<std::size_t>& order) {
  order = hilbert_order(point, width, height);
  const long n = static_cast<long>(order.size()), triangles = static_cast<long>(triangle.size());
  std::vector<int> index(n);
  std::vector<Vec2> ordered(n);
#pragma omp parallel for schedule(static) if (n > (1 << 15))
  for (long i = 0; i < n; ++i) {
    index[order[i]] = static_cast<int>(i);  // a permutation: each entry written once
    ordered[i] = point[order[i]];
  }
#pragma omp parallel for schedule(static) if (triangles > (1 << 15))
  for (long k = 0; k < triangles; ++k) {
    TriangleVertices& t = triangle[k];
    for (int& v : t) v = index[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());  // keeps the orientation
  }
  // Sorted as std::sort would (by first vertex, then second, then third), by a counting pass over the first vertex
  // and a sort of each vertex's few triangles (std::sort of all 3.6 M triangles took 0.12 s).
  std::vector<int> first(order.size() + 1, 0);
  for (const TriangleVertices& t : triangle) ++first[t[0] + 1];
  for (std::size_t v = 1; v < first.size(); ++v) first[v] += first[v - 1];
  std::vector<TriangleVertices> sorted(triangle.size());
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (const TriangleVertices& t : triangle) sorted[next[t[0]]++] = t;
  }
  std::vector<TriangleVertices>().swap(triangle);
#pragma omp parallel for schedule(static) if (n > (1 << 15))
  for (long v = 0; v < n; ++v) std::sort(sorted.begin() + first[v], sorted.begin() + first[v + 1]);
  return make_flat_mesh(width, height, std::move(ordered), std::move(sorted));
}

FlatMesh uniform_flat_mesh(double width, double height, double h) {
  Delaunay triangulation = uniform_triangulation(width, height, h);
  return flatten(triangulation, width, height);
}

}  // namespace curvesmooth
