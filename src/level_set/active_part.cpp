#include "level_set/active_part.hpp"

#include <cmath>
#include <limits>

namespace curvesmooth {

double class_bound(int c) {
  if (c == 0) return 0x1p-63;
  if (c == kGapClasses - 1) return std::numeric_limits<double>::infinity();
  if (c > 252) return 1.0;  // classes 253 and 254 hold no term
  return std::ldexp(1.0 + ((c - 1) % 4 + 1) / 4.0, (c - 1) / 4 - 63);
}

int hot_class(const ClassCounts& counts, double budget) {
  double below = 0.0;
  int hot = 0;
  for (int c = 0; c < kGapClasses; ++c) {
    below += static_cast<double>(counts[c]) * class_bound(c);
    if (below > budget) break;
    hot = c + 1;
  }
  return hot;
}

namespace {
// A mark that other threads may set too, to the same value, in the same pass (a relaxed store: no torn bytes).
void mark(std::uint8_t& flag) { __atomic_store_n(&flag, std::uint8_t{1}, __ATOMIC_RELAXED); }
}  // namespace

void ActivePart::select(const FlatMesh& mesh, const std::vector<std::uint8_t>& triangle_class,
                        const std::vector<std::uint8_t>& vertex_class, int hot) {
  const int vertices = mesh.vertex_count(), triangles = mesh.triangle_count();
  const TriangleVertices* const corners = mesh.triangle.data();
#pragma omp single
  {
    for (const int v : vertex_) local_[v] = -1, vertex_in_[v] = 0;
    for (const int t : triangle_) triangle_in_[t] = 0;
  }
  // Each pass shared among the team (orphaned worksharing loops, each ending with a barrier).
  const auto mark_corners_of = [&](auto&& taken) {  // the vertices of the triangles taken(t)
#pragma omp for schedule(static)
    for (int t = 0; t < triangles; ++t)
      if (taken(t))
        for (const int v : corners[t]) mark(vertex_in_[v]);
  };
  const auto take_triangles_at_marked = [&] {  // every triangle with a marked corner
#pragma omp for schedule(static)
    for (int t = 0; t < triangles; ++t) {
      const TriangleVertices& v = corners[t];
      if (vertex_in_[v[0]] | vertex_in_[v[1]] | vertex_in_[v[2]]) triangle_in_[t] = 1;
    }
  };
  // The seeds: the hot vertices and the vertices of the hot triangles.
#pragma omp for schedule(static)
  for (int v = 0; v < vertices; ++v)
    if (vertex_class[v] >= hot) vertex_in_[v] = 1;
  mark_corners_of([&](int t) { return triangle_class[t] >= hot; });
  // The triangles at a seed, then all their vertices (the ring), then every triangle at one of those.
  take_triangles_at_marked();
  mark_corners_of([&](int t) { return triangle_in_[t] != 0; });
  take_triangles_at_marked();
  // On the team's first thread, whose heap the part's arrays then always come from (another thread's arena would
  // keep them from the rest of the solve when freed: the tile's peak on two threads varied by 140 MB).
#pragma omp master
  {
    // In the whole mesh's order, read off the marks.
    vertex_.clear();
    for (int v = 0; v < vertices; ++v)
      if (vertex_in_[v]) vertex_.push_back(v);
    triangle_.clear();
    for (int t = 0; t < triangles; ++t)
      if (triangle_in_[t]) triangle_.push_back(t);
    build_arrays(mesh);
  }
#pragma omp barrier
}

void ActivePart::build_arrays(const FlatMesh& mesh) {
  stepped_ = static_cast<int>(vertex_.size());
  for (int k = 0; k < stepped_; ++k) local_[vertex_[k]] = k;
  // The resting vertices of the part's triangles, in the order the triangles meet them.
  local_triangle_.resize(triangle_.size());
  for (std::size_t k = 0; k < triangle_.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangle[triangle_[k]][c];
      if (local_[v] < 0) {
        local_[v] = static_cast<int>(vertex_.size());
        vertex_.push_back(v);
      }
      local_triangle_[k][c] = local_[v];
    }
  // The stepped vertices' (triangle, corner) pairs, in triangle order: the whole mesh's order, so q sums the same.
  first_.assign(stepped_ + 1, 0);
  for (const TriangleVertices& v : local_triangle_)
    for (const int local : v)
      if (local < stepped_) ++first_[local + 1];
  for (int k = 0; k < stepped_; ++k) first_[k + 1] += first_[k];
  corner_.resize(first_[stepped_]);
  std::vector<int>& at = scratch_;
  at.assign(first_.begin(), first_.end() - 1);
  for (std::size_t k = 0; k < local_triangle_.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const int local = local_triangle_[k][c];
      if (local < stepped_) corner_[at[local]++] = 4 * static_cast<int>(k) + c;
    }
  record_.resize(triangle_.size());
  dual_step_.resize(triangle_.size());
  phi_.resize(stepped_), xi_.resize(stepped_), psi0_.resize(stepped_), tau_.resize(stepped_), shrink_.resize(stepped_);
  phi_bar_.resize(vertex_.size());
  arrays_ = StepArrays{local_triangle_.data(), record_.data(), dual_step_.data(), first_.data(), corner_.data(),
                       phi_.data(), xi_.data(), phi_bar_.data(), psi0_.data(), tau_.data(), shrink_.data()};
}

void ActivePart::copy_in(const StepArrays& whole, int member, int team) {
  const auto [triangle_begin, triangle_end] = share_of(triangle_count(), member, team);
  for (int k = triangle_begin; k < triangle_end; ++k) {
    record_[k] = whole.record[triangle_[k]];
    dual_step_[k] = whole.dual_step[triangle_[k]];
  }
  const auto [vertex_begin, vertex_end] = share_of(static_cast<int>(vertex_.size()), member, team);
  for (int k = vertex_begin; k < vertex_end; ++k) {
    const int v = vertex_[k];
    if (k >= stepped_) {
      phi_bar_[k] = whole.xi[v];  // resting
      continue;
    }
    phi_[k] = whole.phi[v], xi_[k] = whole.xi[v], phi_bar_[k] = whole.phi_bar[v];
    psi0_[k] = whole.psi0[v], tau_[k] = whole.tau[v], shrink_[k] = whole.shrink[v];
  }
}

void ActivePart::copy_back(const StepArrays& whole, int member, int team) const {
  const auto [triangle_begin, triangle_end] = share_of(triangle_count(), member, team);
  for (int k = triangle_begin; k < triangle_end; ++k) whole.record[triangle_[k]].y = record_[k].y;
  const auto [vertex_begin, vertex_end] = share_of(stepped_, member, team);
  for (int k = vertex_begin; k < vertex_end; ++k) {
    const int v = vertex_[k];
    whole.phi[v] = phi_[k], whole.xi[v] = xi_[k], whole.phi_bar[v] = phi_bar_[k];
  }
}

}  // namespace curvesmooth
