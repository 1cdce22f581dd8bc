#include "level_set/active_part.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <omp.h>

namespace curvesmooth {

namespace {
// The bounds of the classes, once: the hot class is sought on every check (a crop's solve checks some fifteen times).
const std::array<double, kGapClasses>& class_bounds() {
  static const std::array<double, kGapClasses> bounds = [] {
    std::array<double, kGapClasses> bound{};
    bound[0] = 0x1p-63;
    for (int c = 1; c <= 252; ++c) bound[c] = std::ldexp(1.0 + ((c - 1) % 4 + 1) / 4.0, (c - 1) / 4 - 63);
    bound[253] = bound[254] = 1.0;  // classes 253 and 254 hold no term
    bound[kGapClasses - 1] = std::numeric_limits<double>::infinity();
    return bound;
  }();
  return bounds;
}
}  // namespace

double class_bound(int c) { return class_bounds()[c]; }

int hot_class(const ClassCounts& counts, double budget) {
  const std::array<double, kGapClasses>& bound = class_bounds();
  double below = 0.0;
  int hot = 0;
  for (int c = 0; c < kGapClasses; ++c) {
    // An empty class adds nothing (0 times the last class's infinite bound would be NaN, which no test passes).
    if (counts[c] != 0) below += static_cast<double>(counts[c]) * bound[c];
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
  const int member = omp_get_thread_num(), team = omp_get_num_threads();
  // Every pass is shared among the team (orphaned worksharing loops, each ending with a barrier; outside a parallel
  // region they are plain loops), and whatever allocates runs on the team's first thread, whose heap the part's
  // arrays then always come from (another thread's arena would keep them from the rest of the solve when freed: the
  // tile's peak on two threads varied by 140 MB). The last part's marks go first.
  const int last_part = static_cast<int>(vertex_.size());
#pragma omp master
  member_triangles_.resize(team), member_offset_.assign(team + 1, 0);
#pragma omp barrier
#pragma omp for schedule(static)
  for (int k = 0; k < last_part; ++k) local_[vertex_[k]] = -1, vertex_in_[vertex_[k]] = 0;
  // The seeds: the hot vertices and the corners of the hot triangles.
#pragma omp for schedule(static)
  for (int t = 0; t < triangles; ++t)
    if (triangle_class[t] >= hot)
      for (const int v : corners[t]) mark(seed_[v]);
  // The ring: the corners of every triangle at a seed.
#pragma omp for schedule(static)
  for (int t = 0; t < triangles; ++t) {
    const TriangleVertices& v = corners[t];
    const auto seed = [&](int k) { return seed_[v[k]] != 0 || vertex_class[v[k]] >= hot; };
    if (seed(0) || seed(1) || seed(2))
      for (const int c : v) mark(vertex_in_[c]);
  }
  // The part's triangles, every one at a ring vertex, each member listing its own range of the mesh's order, and
  // counting the ring's vertices in its range of vertices.
  const auto [first_vertex, last_vertex] = share_of(vertices, member, team);
  {
    const auto [first, last] = share_of(triangles, member, team);
    std::vector<int> found;  // on this thread's stack while it grows (the members' vectors share cache lines)
    found.swap(member_triangles_[member]);  // with the capacity of the last choice
    found.clear();
    for (int t = first; t < last; ++t) {
      const TriangleVertices& v = corners[t];
      if (vertex_in_[v[0]] | vertex_in_[v[1]] | vertex_in_[v[2]]) found.push_back(t);
    }
    member_triangles_[member].swap(found);
    int ring = 0;
    for (int v = first_vertex; v < last_vertex; ++v) ring += vertex_in_[v] != 0;
    member_offset_[member + 1] = ring;
  }
#pragma omp barrier
#pragma omp master
  {
    std::size_t part_triangles = 0;
    for (const std::vector<int>& found : member_triangles_) part_triangles += found.size();
    triangle_.resize(part_triangles);
    for (int m = 0; m < team; ++m) member_offset_[m + 1] += member_offset_[m];
    stepped_ = member_offset_[team];
    vertex_.resize(stepped_);
  }
#pragma omp barrier
  // In the whole mesh's order: the members' triangles in turn, the ring (stepped) vertices by index, the seeds
  // cleared on the way.
  {
    std::size_t at = 0;
    for (int m = 0; m < member; ++m) at += member_triangles_[m].size();
    std::copy(member_triangles_[member].begin(), member_triangles_[member].end(), triangle_.begin() + at);
    int k = member_offset_[member];
    for (int v = first_vertex; v < last_vertex; ++v) {
      seed_[v] = 0;
      if (vertex_in_[v]) vertex_[k] = v, local_[v] = k, ++k;
    }
  }
#pragma omp barrier
  build_arrays(mesh, member, team);
}

void ActivePart::build_arrays(const FlatMesh& mesh, int member, int team) {
  const int part_triangles = static_cast<int>(triangle_.size());
  const auto [first_vertex, last_vertex] = share_of(mesh.vertex_count(), member, team);
  // The resting vertices: the corners of the part's triangles that do not step, marked (in seed_, clear now), then
  // listed after the stepped ones by index. Their order changes no value: a resting vertex is only read.
#pragma omp for schedule(static)
  for (int k = 0; k < part_triangles; ++k)
    for (const int v : mesh.triangle[triangle_[k]])
      if (local_[v] < 0) mark(seed_[v]);
  {
    int resting = 0;
    for (int v = first_vertex; v < last_vertex; ++v) resting += seed_[v] != 0;
    member_offset_[member + 1] = resting;
  }
#pragma omp barrier
#pragma omp master
  {
    member_offset_[0] = stepped_;
    for (int m = 0; m < team; ++m) member_offset_[m + 1] += member_offset_[m];
    vertex_.resize(member_offset_[team]);
    local_triangle_.resize(part_triangles);
    record_.resize(part_triangles);
    dual_step_.resize(part_triangles);
    phi_.resize(stepped_), xi_.resize(stepped_), psi0_.resize(stepped_), tau_.resize(stepped_), shrink_.resize(stepped_);
    phi_bar_.resize(vertex_.size());
    first_.assign(stepped_ + 1, 0);
  }
#pragma omp barrier
  {
    int k = member_offset_[member];
    for (int v = first_vertex; v < last_vertex; ++v)
      if (seed_[v]) seed_[v] = 0, vertex_[k] = v, local_[v] = k, ++k;
  }
#pragma omp barrier
  // The part's triangles in its own numbers, and how many (triangle, corner) pairs each stepped vertex has.
#pragma omp for schedule(static)
  for (int k = 0; k < part_triangles; ++k)
    for (int c = 0; c < 3; ++c) {
      const int local = local_[mesh.triangle[triangle_[k]][c]];
      local_triangle_[k][c] = local;
      if (local < stepped_) __atomic_fetch_add(&first_[local + 1], 1, __ATOMIC_RELAXED);
    }
#pragma omp master
  {
    for (int k = 0; k < stepped_; ++k) first_[k + 1] += first_[k];
    corner_.resize(first_[stepped_]);
    scratch_.assign(first_.begin(), first_.end() - 1);
  }
#pragma omp barrier
  // The stepped vertices' pairs (as 4 k + c), placed in any order, then sorted: triangle order, the whole mesh's,
  // so that q sums the same.
#pragma omp for schedule(static)
  for (int k = 0; k < part_triangles; ++k)
    for (int c = 0; c < 3; ++c) {
      const int local = local_triangle_[k][c];
      if (local < stepped_) corner_[__atomic_fetch_add(&scratch_[local], 1, __ATOMIC_RELAXED)] = 4 * k + c;
    }
#pragma omp for schedule(static)
  for (int k = 0; k < stepped_; ++k) std::sort(corner_.begin() + first_[k], corner_.begin() + first_[k + 1]);
#pragma omp master
  arrays_ = StepArrays{local_triangle_.data(), record_.data(), dual_step_.data(), first_.data(), corner_.data(),
                       phi_.data(), xi_.data(), phi_bar_.data(), psi0_.data(), tau_.data(), shrink_.data()};
#pragma omp barrier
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
