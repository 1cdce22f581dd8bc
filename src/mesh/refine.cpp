#include "mesh/refine.hpp"

#include "mesh/hilbert_order.hpp"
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

bool exceeds(VertexHandle a, VertexHandle b, double threshold) {
  return normalized_length_exceeds(edge_length(a, b), a->info().size, b->info().size, threshold);
}
bool is_long(VertexHandle a, VertexHandle b) { return exceeds(a, b, std::sqrt(2.0)); }

struct Side {
  double width, height;
  bool on_boundary(const CgalPoint& p) const {
    return p.x() == 0.0 || p.y() == 0.0 || p.x() == width || p.y() == height;
  }
  bool is_corner(const CgalPoint& p) const {
    return (p.x() == 0.0 || p.x() == width) && (p.y() == 0.0 || p.y() == height);
  }
};

// The vertices whose flags are set, each listed once, when its flag goes up: a pass reads its list instead of
// every vertex of the triangulation (23 passes over 4 million vertices on the 2048 px nucleus tile). A removed
// vertex is never listed: contraction removes only vertices none of whose flags is up (see contract_short_edges).
struct FlaggedVertices {
  std::vector<VertexHandle> split, contraction;
  std::vector<VertexHandle>& of(bool VertexInfo::*flag) {
    return flag == &VertexInfo::unseen_by_split ? split : contraction;
  }
};

void raise_flag(VertexHandle v, bool VertexInfo::*flag, FlaggedVertices& flagged) {
  if (v->info().*flag) return;
  v->info().*flag = true;
  flagged.of(flag).push_back(v);
}

// The edges with an end flagged, each once, with the lexicographically smaller end first (CGAL's point order is
// lexicographic in x, y); the flags are cleared. In no fixed order: callers sort what they keep. Only edges that
// changed need looking at again: a Delaunay insertion's new edges all meet the new vertex, a removal's all join the
// removed vertex's neighbours.
std::vector<std::pair<VertexHandle, VertexHandle>> take_flagged_edges(Delaunay& triangulation, bool VertexInfo::*flag,
                                                                      FlaggedVertices& listed) {
  std::vector<VertexHandle> flagged;
  flagged.swap(listed.of(flag));
  std::vector<std::pair<VertexHandle, VertexHandle>> edges;
  if (flagged.size() == triangulation.number_of_vertices()) {  // all of them: CGAL's edge list is the quicker walk
    edges.reserve(3 * flagged.size());
    for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
      VertexHandle a = e->first->vertex(Delaunay::cw(e->second)), b = e->first->vertex(Delaunay::ccw(e->second));
      if (b->point() < a->point()) std::swap(a, b);
      edges.push_back({a, b});
    }
    for (VertexHandle v : flagged) v->info().*flag = false;
    return edges;
  }
  for (VertexHandle v : flagged) {
    v->info().*flag = false;  // an edge with both ends flagged is taken at its second end
    auto neighbour = triangulation.incident_vertices(v), first = neighbour;
    do {
      if (triangulation.is_infinite(neighbour) || neighbour->info().*flag) continue;
      if (neighbour->point() < v->point())
        edges.push_back({neighbour, v});
      else
        edges.push_back({v, neighbour});
    } while (++neighbour != first);
  }
  return edges;
}

void flag_new_edges(VertexHandle v, FlaggedVertices& flagged) {
  raise_flag(v, &VertexInfo::unseen_by_split, flagged);
  raise_flag(v, &VertexInfo::unseen_by_contraction, flagged);
}

// A contraction's test looks at the candidate's neighbours (makes_long_edge): a vertex whose set of neighbours, or
// a neighbour's size, changed has its edges looked at again by the next contraction pass.
void flag_for_contraction_around(Delaunay& triangulation, VertexHandle v, FlaggedVertices& flagged) {
  auto neighbour = triangulation.incident_vertices(v), first = neighbour;
  do {
    if (!triangulation.is_infinite(neighbour)) raise_flag(neighbour, &VertexInfo::unseen_by_contraction, flagged);
  } while (++neighbour != first);
}

// One pass of midpoint splits of every too-long edge not yet looked at; returns how many were split. New
// vertices are marked kept when `keep` is set, and get their size and psi0 from `field` when it is given. The pass
// stops once the triangulation has more than vertex_cap vertices.
int split_long_edges(Delaunay& triangulation, const Side& side, bool keep, const SizeField& field, double vertex_cap,
                     FlaggedVertices& flagged) {
  struct Midpoint {
    CgalPoint point;
    double size;
    VertexHandle near;  // an end of the split edge: where point location starts
  };
  std::vector<Midpoint> midpoints;
  for (const auto& [a, b] : take_flagged_edges(triangulation, &VertexInfo::unseen_by_split, flagged)) {
    if (!is_long(a, b)) continue;
    const CgalPoint mid(0.5 * (a->point().x() + b->point().x()), 0.5 * (a->point().y() + b->point().y()));
    midpoints.push_back({mid, 0.5 * (a->info().size + b->info().size), a});
  }
  // Inserted along a Hilbert curve, each walk starting at the previous vertex, so that consecutive insertions
  // touch neighbouring memory; ties (within a cell of 2^-24 of a side) by the points' order, so the order never
  // depends on CGAL's storage. The pass's points are fixed before any is inserted, so the triangulation after it,
  // the Delaunay triangulation of a given point set (made unique by CGAL's symbolic perturbation), does not depend on
  // the order either; only a pass cut short by vertex_cap keeps another subset.
  std::vector<Vec2> points;
  points.reserve(midpoints.size());
  for (const Midpoint& m : midpoints) points.push_back({m.point.x(), m.point.y()});
  const std::vector<std::size_t> order = hilbert_order(points, side.width, side.height);
  std::vector<double> psi0(midpoints.size(), std::numeric_limits<double>::quiet_NaN());
  if (field) {  // evaluated in the Hilbert order, where each query starts near the previous one's answer
    std::vector<Vec2> ordered;
    ordered.reserve(order.size());
    for (std::size_t k : order) ordered.push_back(points[k]);
    std::vector<double> ordered_psi0, ordered_size;
    field(ordered, ordered_psi0, ordered_size);
    for (std::size_t j = 0; j < order.size(); ++j) psi0[order[j]] = ordered_psi0[j], midpoints[order[j]].size = ordered_size[j];
  }
  int splits = 0;
  Delaunay::Face_handle hint = midpoints.empty() ? Delaunay::Face_handle() : midpoints[order[0]].near->face();
  for (std::size_t k : order) {
    if (static_cast<double>(triangulation.number_of_vertices()) > vertex_cap) break;
    const auto& [point, size, near] = midpoints[k];
    const std::size_t before = triangulation.number_of_vertices();
    const VertexHandle v = triangulation.insert(point, hint);
    hint = v->face();
    if (triangulation.number_of_vertices() == before) continue;  // coincided with an existing vertex
    v->info().size = size;
    v->info().psi0 = psi0[k];
    v->info().kept = keep;
    flag_new_edges(v, flagged);
    flag_for_contraction_around(triangulation, v, flagged);  // every vertex that gained or lost an edge is v's neighbour
    ++splits;
  }
  return splits;
}

// One pass of contractions: for each too-short edge (shortest first) remove one end, never a corner,
// and leave the neighbourhood of a removed vertex alone until the next pass so removals don't pile up. A removed
// vertex has no flag up: the pass starts with every contraction flag taken, after a split pass that split nothing
// took every split flag, and the flags it raises are on removed vertices' neighbours, which are never removed in
// the same pass (`touched`).
int contract_short_edges(Delaunay& triangulation, const Side& side, FlaggedVertices& flagged) {
  int index = 0;
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
    v->info().index = index++;
  // Which vertex goes must not depend on CGAL's storage order: edges are taken shortest first, ties broken by
  // their ends' coordinates.
  std::vector<std::pair<double, std::pair<VertexHandle, VertexHandle>>> short_edges;
  for (const auto& edge : take_flagged_edges(triangulation, &VertexInfo::unseen_by_contraction, flagged)) {
    if (exceeds(edge.first, edge.second, 1.0 / std::sqrt(2.0))) continue;
    const double length = normalized(edge.first, edge.second);
    if (length < 1.0 / std::sqrt(2.0)) short_edges.push_back({length, edge});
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
    const bool a_fixed = a->info().kept || side.is_corner(a->point()) ||
                         (side.on_boundary(a->point()) && !side.on_boundary(b->point()));
    const bool b_fixed = b->info().kept || side.is_corner(b->point()) ||
                         (side.on_boundary(b->point()) && !side.on_boundary(a->point()));
    if (a_fixed && b_fixed) continue;
    if (a_fixed) std::swap(a, b);
    // Contracting a onto b joins b to a's other neighbours: refuse when that makes a long edge,
    // or the next split pass would put the vertex back and the passes would never settle.
    bool makes_long_edge = false;
    auto neighbour = triangulation.incident_vertices(a), first = neighbour;
    do {
      if (!triangulation.is_infinite(neighbour) && neighbour != b && is_long(neighbour, b))
        makes_long_edge = true;
    } while (!makes_long_edge && ++neighbour != first);
    if (makes_long_edge) continue;
    doomed.push_back(a);
    touched[a->info().index] = touched[b->info().index] = 1;
    auto circulator = triangulation.incident_vertices(a), done = circulator;
    do {
      if (triangulation.is_infinite(circulator)) continue;
      touched[circulator->info().index] = 1;
      flag_new_edges(circulator, flagged);  // the hole's new edges join these
    } while (++circulator != done);
  }
  for (VertexHandle v : doomed) triangulation.remove(v);
  return static_cast<int>(doomed.size());
}


}  // namespace

RefineStats refine_to_sizes(Delaunay& triangulation, double width, double height, const SizeField& field,
                            double vertex_cap, int max_passes) {
  const Side side{width, height};
  RefineStats stats;
  // A removal re-triangulates its hole by Delaunay, which can join two of its neighbours by an edge too long
  // for their sizes; the next split puts a vertex back near the removed one. Those vertices are kept, or
  // split and contraction would undo each other pass after pass (measured: 223 vertices a pass, to the cap).
  // Only what changed since the last refinement is looked at: vertices whose size changed, with their neighbours.
  // Everything, the first time (NaN sizes). A vertex kept last time stays kept until its own size changes: its short
  // edge going at the next refinement left the same long edge, and the split put it back, so every later
  // refinement of the loop split and contracted the same vertices (about 200 on the nucleus tile's corner at R 16 px)
  // and never came back unchanged.
  FlaggedVertices flagged;
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) {
    // Flags a refinement stopped early (pass cap, vertex budget) left up are listed too.
    if (v->info().unseen_by_split) flagged.split.push_back(v);
    if (v->info().unseen_by_contraction) flagged.contraction.push_back(v);
  }
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) {
    VertexInfo& info = v->info();
    const bool resized = !(info.size == info.refined_size);  // NaN compares unequal
    if (!resized) continue;
    flag_new_edges(v, flagged);
    flag_for_contraction_around(triangulation, v, flagged);
    info.kept = false;
  }
  bool contracted = false;
  bool settled = false;
  for (int pass = 0; pass < max_passes; ++pass) {
    ++stats.passes;
    const int splits = split_long_edges(triangulation, side, contracted, field, vertex_cap, flagged);
    stats.splits += splits;
    if (static_cast<double>(triangulation.number_of_vertices()) > vertex_cap) {
      stats.over_budget = true;
      break;
    }
    if (splits > 0) continue;  // split until nothing is too long, then contract
    const int removals = contract_short_edges(triangulation, side, flagged);
    stats.removals += removals;
    contracted = true;
    if (removals == 0) {
      settled = true;
      break;
    }
  }
  // Settled, no edge is too long and every short one was looked at; stopped at the pass cap, the next refinement
  // must look at everything again.
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
    v->info().refined_size = settled ? v->info().size : std::numeric_limits<double>::quiet_NaN();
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
