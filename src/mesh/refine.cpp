#include "mesh/refine.hpp"

#include "mesh/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

namespace curvesmooth {

namespace {

using VertexHandle = Delaunay::Vertex_handle;

double edge_length(VertexHandle a, VertexHandle b) {
  const double dx = a->point().x() - b->point().x(), dy = a->point().y() - b->point().y();
  return std::sqrt(dx * dx + dy * dy);
}

double normalized(VertexHandle a, VertexHandle b) {
  return normalized_length(edge_length(a, b), a->info().size, b->info().size);
}

struct Side {
  double width, height;
  bool on_boundary(const CgalPoint& p) const {
    return p.x() == 0.0 || p.y() == 0.0 || p.x() == width || p.y() == height;
  }
  bool is_corner(const CgalPoint& p) const {
    return (p.x() == 0.0 || p.x() == width) && (p.y() == 0.0 || p.y() == height);
  }
};

// One pass of midpoint splits of every too-long edge; returns how many were split.
int split_long_edges(Delaunay& triangulation) {
  struct Midpoint {
    CgalPoint point;
    double size;
    VertexHandle near;  // an end of the split edge: where point location starts
  };
  std::vector<Midpoint> midpoints;
  for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
    const VertexHandle a = e->first->vertex(Delaunay::cw(e->second));
    const VertexHandle b = e->first->vertex(Delaunay::ccw(e->second));
    if (normalized(a, b) <= std::sqrt(2.0)) continue;
    const CgalPoint mid(0.5 * (a->point().x() + b->point().x()), 0.5 * (a->point().y() + b->point().y()));
    midpoints.push_back({mid, 0.5 * (a->info().size + b->info().size), a});
  }
  int splits = 0;
  for (const auto& [point, size, near] : midpoints) {
    const std::size_t before = triangulation.number_of_vertices();
    // Vertex handles survive insertions, so the edge's end is a valid start for the walk.
    const VertexHandle v = triangulation.insert(point, near->face());
    if (triangulation.number_of_vertices() == before) continue;  // coincided with an existing vertex
    v->info().size = size;
    v->info().psi0 = std::numeric_limits<double>::quiet_NaN();
    ++splits;
  }
  return splits;
}

// One pass of contractions: for each too-short edge (shortest first) remove one end, never a corner,
// and leave the neighbourhood of a removed vertex alone until the next pass so removals don't pile up.
int contract_short_edges(Delaunay& triangulation, const Side& side) {
  int index = 0;
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
    v->info().index = index++;
  // Which vertex goes must not depend on CGAL's storage order (which face holds an edge, which edge
  // comes first), so each edge is written with its lexicographically smaller end first, and edges are
  // taken shortest first with ties broken by those coordinates (CGAL's point order is lexicographic in x, y).
  std::vector<std::pair<double, std::pair<VertexHandle, VertexHandle>>> short_edges;
  for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
    VertexHandle a = e->first->vertex(Delaunay::cw(e->second));
    VertexHandle b = e->first->vertex(Delaunay::ccw(e->second));
    if (b->point() < a->point()) std::swap(a, b);
    const double length = normalized(a, b);
    if (length < 1.0 / std::sqrt(2.0)) short_edges.push_back({length, {a, b}});
  }
  auto key = [](const std::pair<double, std::pair<VertexHandle, VertexHandle>>& item) {
    const CgalPoint& a = item.second.first->point();
    const CgalPoint& b = item.second.second->point();
    return std::make_tuple(item.first, a.x(), a.y(), b.x(), b.y());
  };
  std::sort(short_edges.begin(), short_edges.end(), [&](const auto& x, const auto& y) { return key(x) < key(y); });
  std::vector<char> touched(index, 0);
  std::vector<VertexHandle> doomed;
  for (const auto& item : short_edges) {
    VertexHandle a = item.second.first, b = item.second.second;
    if (touched[a->info().index] || touched[b->info().index]) continue;
    // Keep the finer vertex: remove the one asking for the coarser size, unless it is a corner or
    // it is on a side and the other is not (the sides must keep their vertices where they are).
    if (a->info().size < b->info().size) std::swap(a, b);  // a = candidate to remove
    const bool a_fixed = side.is_corner(a->point()) ||
                         (side.on_boundary(a->point()) && !side.on_boundary(b->point()));
    const bool b_fixed = side.is_corner(b->point()) ||
                         (side.on_boundary(b->point()) && !side.on_boundary(a->point()));
    if (a_fixed && b_fixed) continue;
    if (a_fixed) std::swap(a, b);
    // Contracting a onto b joins b to a's other neighbours: refuse when that makes a long edge,
    // or the next split pass would put the vertex back and the passes would never settle.
    bool makes_long_edge = false;
    auto neighbour = triangulation.incident_vertices(a), first = neighbour;
    do {
      if (!triangulation.is_infinite(neighbour) && neighbour != b &&
          normalized(neighbour, b) > std::sqrt(2.0))
        makes_long_edge = true;
    } while (!makes_long_edge && ++neighbour != first);
    if (makes_long_edge) continue;
    doomed.push_back(a);
    touched[a->info().index] = touched[b->info().index] = 1;
    auto circulator = triangulation.incident_vertices(a), done = circulator;
    do {
      if (!triangulation.is_infinite(circulator)) touched[circulator->info().index] = 1;
    } while (++circulator != done);
  }
  for (VertexHandle v : doomed) triangulation.remove(v);
  return static_cast<int>(doomed.size());
}


}  // namespace

RefineStats refine_to_sizes(Delaunay& triangulation, double width, double height, int max_passes) {
  const Side side{width, height};
  RefineStats stats;
  for (int pass = 0; pass < max_passes; ++pass) {
    ++stats.passes;
    const int splits = split_long_edges(triangulation);
    stats.splits += splits;
    if (splits > 0) continue;  // split until nothing is too long, then contract
    const int removals = contract_short_edges(triangulation, side);
    stats.removals += removals;
    if (removals == 0) break;
  }
  return stats;
}

double conforming_edge_fraction(const Delaunay& triangulation) {
  long good = 0, total = 0;
  for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
    const VertexHandle a = e->first->vertex(Delaunay::cw(e->second));
    const VertexHandle b = e->first->vertex(Delaunay::ccw(e->second));
    const double length = normalized(a, b);
    ++total;
    if (length >= 1.0 / std::sqrt(2.0) && length <= std::sqrt(2.0)) ++good;
  }
  return total > 0 ? static_cast<double>(good) / total : 1.0;
}

}  // namespace curvesmooth
