#include "level_set/zero_contour.hpp"

#include "first_exception.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace curvesmooth {

namespace {

bool is_inside(double phi) { return phi < 0.0; }

// The crossing on edge (inside vertex a, outside vertex b): phi_a < 0 <= phi_b, translated by `offset`.
// Interpolated from the edge's lexicographically smaller end u, t = phi_u / (phi_u - phi_v): the same bits for
// phi and -phi (negation is exact and rounding symmetric) and for either orientation, and offset is added to u
// before the step, so two fields on two crops that are each other's negatives (the labels of a partition)
// give their shared boundary the same points.
Vec2 crossing(Vec2 pa, Vec2 pb, double phi_a, double phi_b, Vec2 offset) {
  // phi_b == 0: the crossing is the vertex b itself, exactly, so that the crossings of all the edges at b
  // coincide bit for bit (pa + 1 * (pb - pa) can miss pb by an ulp).
  if (phi_b == 0.0) return pb + offset;
  const bool a_first = pa.x < pb.x || (pa.x == pb.x && pa.y < pb.y);
  const Vec2 u = a_first ? pa : pb, v = a_first ? pb : pa;
  const double phi_u = a_first ? phi_a : phi_b, phi_v = a_first ? phi_b : phi_a;
  const double t = phi_u / (phi_u - phi_v);
  return (u + offset) + t * (v - u);
}

// Calls emit(edge_from, edge_to) with the two crossed edges of triangle v if its corners' signs differ, ordered so
// the inside lies on the left. An edge is given as its (inside, outside) vertex pair.
template <class Emit>
void zero_segment_of(const TriangleVertices& v, const std::vector<double>& phi, Emit emit) {
  const bool in0 = is_inside(phi[v[0]]), in1 = is_inside(phi[v[1]]), in2 = is_inside(phi[v[2]]);
  if (in0 == in1 && in1 == in2) return;
  // k = the vertex whose side differs from the other two; a, b, c counter-clockwise from it.
  const int k = (in0 != in1 && in0 != in2) ? 0 : (in1 != in0 && in1 != in2) ? 1 : 2;
  const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
  // For a counter-clockwise triangle with a alone inside, crossing(ab) -> crossing(ca) has a on
  // its left; when a is alone outside the segment runs the other way.
  if (is_inside(phi[a]))
    emit(a, b, a, c);
  else
    emit(c, a, b, a);
}

bool crosses(const TriangleVertices& v, const std::vector<double>& phi) {
  const bool in0 = is_inside(phi[v[0]]);
  return is_inside(phi[v[1]]) != in0 || is_inside(phi[v[2]]) != in0;
}

// Calls visit(t) for the triangles with corners of both signs, in triangle order. On a large mesh the threads find
// them in contiguous ranges, each appending to a list of its own, and the lists are read in order.
template <class Visit>
void for_each_crossed_triangle(const FlatMesh& mesh, const std::vector<double>& phi, Visit visit) {
  const long triangles = mesh.triangle_count();
  if (triangles <= (1 << 14)) {
    for (int t = 0; t < triangles; ++t)
      if (crosses(mesh.triangle[t], phi)) visit(t);
    return;
  }
  std::vector<std::vector<int>> crossed(omp_get_max_threads());  // a team is at most that large
  FirstException failure;
#pragma omp parallel
  failure.run([&] {
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    std::vector<int>& mine = crossed[thread];
    for (long t = triangles * thread / threads, end = triangles * (thread + 1) / threads; t < end; ++t)
      if (crosses(mesh.triangle[t], phi)) mine.push_back(static_cast<int>(t));
  });
  failure.rethrow();
  for (const std::vector<int>& list : crossed)
    for (const int t : list) visit(t);
}

// Position along the rectangle's boundary, counter-clockwise from (0,0) (x-right, y-up sense).
double boundary_parameter(Vec2 p, double w, double h) {
  const double tol = 1e-12 * (w + h);
  if (std::abs(p.y) <= tol) return std::clamp(p.x, 0.0, w);
  if (std::abs(p.x - w) <= tol) return w + std::clamp(p.y, 0.0, h);
  if (std::abs(p.y - h) <= tol) return w + h + (w - std::clamp(p.x, 0.0, w));
  return 2.0 * w + h + (h - std::clamp(p.y, 0.0, h));
}

// Order of a chain end or start along the rectangle's boundary, counter-clockwise. Two such nodes share a
// position only at a boundary vertex with phi = 0, where the crossings of its two boundary edges meet; the
// node on the edge behind the vertex (its inside vertex has a smaller parameter, modulo the perimeter)
// comes first, so an end there goes on along the boundary instead of jumping to another piece's start.
struct BoundaryKey {
  double s = 0.0;
  int side = 0;  // -1: the node's inside vertex lies behind it along the boundary, +1: ahead
  bool operator<(const BoundaryKey& o) const { return s < o.s || (s == o.s && side < o.side); }
};

BoundaryKey boundary_key(Vec2 p, Vec2 inside_vertex, double w, double h) {
  const double perimeter = 2.0 * (w + h);
  const double s = boundary_parameter(p, w, h);
  double offset = boundary_parameter(inside_vertex, w, h) - s;
  if (offset > 0.5 * perimeter) offset -= perimeter;
  if (offset <= -0.5 * perimeter) offset += perimeter;
  return {s, offset < 0.0 ? -1 : 1};
}

}  // namespace

ZeroSegments zero_segments(const FlatMesh& mesh, const std::vector<double>& phi) {
  // The first pair is written (inside, outside) or (outside, inside); normalize.
  const auto point = [&](int p, int q) {
    return is_inside(phi[p]) ? crossing(mesh.point[p], mesh.point[q], phi[p], phi[q], {0.0, 0.0})
                             : crossing(mesh.point[q], mesh.point[p], phi[q], phi[p], {0.0, 0.0});
  };
  // A crossed triangle holds one segment: listed first, the segments are computed on all threads of a large mesh,
  // in the same order.
  std::vector<int> crossed;
  for_each_crossed_triangle(mesh, phi, [&](int t) { crossed.push_back(t); });
  const long count = static_cast<long>(crossed.size());
  ZeroSegments segments;
  segments.a.resize(crossed.size());
  segments.b.resize(crossed.size());
#pragma omp parallel for schedule(static) if (mesh.triangle_count() > (1 << 14))
  for (long k = 0; k < count; ++k)
    zero_segment_of(mesh.triangle[crossed[k]], phi, [&](int i0, int o0, int i1, int o1) {
      segments.a[k] = point(i0, o0);
      segments.b[k] = point(i1, o1);
    });
  return segments;
}

std::vector<Polyline> zero_contour(const FlatMesh& mesh, const std::vector<double>& phi, Vec2 offset) {
  // One node per crossed edge, numbered in the order the walk first meets it: its point in the mesh's frame (for
  // the walk along the sides) and translated (the output). An edge is found through its inside vertex, whose
  // crossed edges are a short list (at most its degree): first_at_inside[vertex], then next_at_inside[node].
  std::vector<int> first_at_inside(phi.size(), -1), next_at_inside, node_outside;
  std::vector<Vec2> node_point, node_output;
  const bool translated = offset.x != 0.0 || offset.y != 0.0;
  std::vector<int> node_inside;  // the edge's inside vertex
  std::vector<int> next, has_incoming;
  auto node = [&](int p, int q) {
    const int inside = is_inside(phi[p]) ? p : q, outside = is_inside(phi[p]) ? q : p;
    for (int n = first_at_inside[inside]; n >= 0; n = next_at_inside[n])
      if (node_outside[n] == outside) return n;
    const int added = static_cast<int>(node_point.size());
    next_at_inside.push_back(first_at_inside[inside]);
    first_at_inside[inside] = added;
    node_outside.push_back(outside);
    node_point.push_back(crossing(mesh.point[inside], mesh.point[outside], phi[inside], phi[outside], {0.0, 0.0}));
    node_output.push_back(translated ? crossing(mesh.point[inside], mesh.point[outside], phi[inside], phi[outside], offset)
                                     : node_point.back());
    node_inside.push_back(inside);
    next.push_back(-1);
    has_incoming.push_back(0);
    return added;
  };
  for_each_crossed_triangle(mesh, phi, [&](int t) {
    zero_segment_of(mesh.triangle[t], phi, [&](int p0, int q0, int p1, int q1) {
      const int from = node(p0, q0), to = node(p1, q1);
      next[from] = to;
      has_incoming[to] = 1;
    });
  });

  const double w = mesh.width, h = mesh.height;
  std::vector<Polyline> rings;
  std::vector<char> used(node_point.size(), 0);

  // Open chains start and end on the rectangle's sides; close them along the sides, counter-clockwise,
  // from each chain's end to the nearest chain start, taking the corners passed on the way.
  std::vector<std::pair<BoundaryKey, int>> starts;  // (position along the boundary, node)
  auto key_of = [&](int n) { return boundary_key(node_point[n], mesh.point[node_inside[n]], w, h); };
  for (int n = 0; n < static_cast<int>(node_point.size()); ++n)
    if (!has_incoming[n]) starts.push_back({key_of(n), n});
  std::sort(starts.begin(), starts.end(),
            [](const auto& a, const auto& b) { return a.first < b.first || (!(b.first < a.first) && a.second < b.second); });
  const double perimeter = 2.0 * (w + h);
  const double corner_parameter[4] = {0.0, w, w + h, 2.0 * w + h};
  const Vec2 corner_point[4] = {Vec2{0, 0} + offset, Vec2{w, 0} + offset, Vec2{w, h} + offset, Vec2{0, h} + offset};
  for (const auto& [unused, first] : starts) {
    if (used[first]) continue;
    Polyline ring;
    int chain = first;
    while (!used[chain]) {
      int n = chain;
      int last = n;
      while (n >= 0) {
        used[n] = 1;
        ring.push_back(node_output[n]);
        last = n;
        n = next[n];
      }
      const BoundaryKey end = key_of(last);
      auto after = std::upper_bound(starts.begin(), starts.end(), end,
                                    [](const BoundaryKey& k, const auto& start) { return k < start.first; });
      double span;
      if (after == starts.end()) {
        // Past the last start: wrap around through the boundary parameter's origin (0, 0).
        after = starts.begin();
        span = after->first.s - end.s + perimeter;
      } else {
        span = after->first.s - end.s;
      }
      // Collect corners by their offset, then add them sorted.
      std::vector<std::pair<double, int>> passed;
      for (int c = 0; c < 4; ++c) {
        double offset = corner_parameter[c] - end.s;
        if (offset <= 0.0) offset += perimeter;
        if (offset < span) passed.push_back({offset, c});
      }
      std::sort(passed.begin(), passed.end());
      for (const auto& corner : passed) ring.push_back(corner_point[corner.second]);
      chain = after->second;
    }
    rings.push_back(std::move(ring));
  }

  // Closed cycles inside the domain.
  for (int n0 = 0; n0 < static_cast<int>(node_point.size()); ++n0) {
    if (used[n0]) continue;
    Polyline ring;
    for (int n = n0; n >= 0 && !used[n]; n = next[n]) {
      used[n] = 1;
      ring.push_back(node_output[n]);
    }
    rings.push_back(std::move(ring));
  }

  // No crossing on the sides but the sides themselves inside: the rectangle is an outer ring.
  if (starts.empty() && !mesh.triangle.empty() && is_inside(phi[mesh.corner[0]]))
    rings.push_back({corner_point[0], corner_point[1], corner_point[2], corner_point[3]});

  // Tidy: drop repeated points (a crossing at a vertex with phi = 0 is shared by several edges).
  std::vector<Polyline> tidy;
  for (Polyline& ring : rings) {
    Polyline out;
    for (const Vec2& p : ring)
      if (out.empty() || p.x != out.back().x || p.y != out.back().y) out.push_back(p);
    while (out.size() > 1 && out.front().x == out.back().x && out.front().y == out.back().y) out.pop_back();
    double twice_area = 0.0;
    for (std::size_t k = 0; k < out.size(); ++k) twice_area += cross(out[k], out[(k + 1) % out.size()]);
    if (out.size() >= 3 && twice_area != 0.0) tidy.push_back(std::move(out));
  }
  return tidy;
}

}  // namespace curvesmooth
