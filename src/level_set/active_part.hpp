#pragma once
// The part of the mesh the primal-dual solver steps between two checks of the duality gap (issue 15).
#include "mesh/flat_mesh.hpp"
#include "mesh/vec2.hpp"
#include "uninitialized_vector.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace curvesmooth {

/// Member `member`'s share of `count` items split among a team of `team`: [first, second).
inline std::pair<int, int> share_of(int count, int member, int team) {
  return {static_cast<int>(static_cast<long>(member) * count / team),
          static_cast<int>(static_cast<long>(member + 1) * count / team)};
}

/// One triangle's dual variable y_T and its three |T| grad(hat_k)_T: 64 bytes, a cache line.
struct TriangleDual {
  Vec2 y;
  std::array<Vec2, 3> weighted;
};

/// What a primal-dual step reads and writes, of the whole mesh or of an ActivePart: the triangles (vertex indices),
/// their duals and dual steps; the CSR of each stepped vertex's (triangle, corner) pairs, as 4 t + k in triangle
/// order; and per vertex phi, xi, phi_bar, psi0, tau and the shrink tau w.
struct StepArrays {
  const TriangleVertices* triangle = nullptr;
  TriangleDual* record = nullptr;
  const double* dual_step = nullptr;
  const int* first = nullptr;
  const int* corner = nullptr;
  double* phi = nullptr;
  double* xi = nullptr;
  double* phi_bar = nullptr;
  const double* psi0 = nullptr;
  const double* tau = nullptr;
  const double* shrink = nullptr;
};

/// Local gaps. P - D is a sum of terms each >= 0: per triangle |T| (|grad xi_T| - y_T . grad xi_T), per vertex
/// w_i |d_i| + q_i d_i + B max(0, |q_i| - w_i), d_i = xi_i - psi0_i (docs/SPEC.md section 3, "Steps between
/// checks"). A check classes them by size, from their bits: class 0 holds the terms below 2^-63 (and those <= 0, from
/// rounding); class c in [1, 252] the terms (1 + f) 2^E with E = (c - 1) / 4 - 63 and f in the ((c - 1) % 4)-th
/// quarter of [0, 1); the last class the terms >= 1.
constexpr int kGapClasses = 256;
using ClassCounts = std::array<long, kGapClasses>;

inline std::uint8_t gap_class(double term) {
  if (!(term >= 0x1p-63)) return 0;
  if (term >= 1.0) return kGapClasses - 1;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &term, sizeof bits);
  const int exponent = static_cast<int>(bits >> 52) - 1023;  // in [-63, -1]
  return static_cast<std::uint8_t>(4 * (exponent + 63) + static_cast<int>((bits >> 50) & 3) + 1);
}

/// An upper bound of class c's terms (+infinity for the last).
double class_bound(int c);

/// The lowest class whose elements, with all above it, step: the classes below it sum to at most `budget` by their
/// bounds (integer counts: the same for every thread count). 0 when no class may rest.
int hot_class(const ClassCounts& counts, double budget);

/// The elements that step between two checks (docs/SPEC.md section 3, "Steps between checks"): the seeds (the
/// vertices whose local gap is in a hot class, and the vertices of such triangles), the triangles at them, those
/// triangles' vertices (a ring) and every triangle at one of these, so that a stepped vertex's q reads only stepped
/// duals. Copied into arrays of their own in the whole mesh's order, so that the part's steps stream through memory
/// as the whole mesh's do: its stepped vertices first, then the resting vertices of its triangles (read only, at
/// phi_bar = xi). The copies keep their capacity from one check to the next.
class ActivePart {
 public:
  explicit ActivePart(int vertices) : local_(vertices, -1), seed_(vertices, 0), vertex_in_(vertices, 0) {}

  /// Picks the part from the classes of the local gaps at the last check. Called by every thread of the enclosing
  /// parallel region (or outside one): its passes over the mesh are shared among them, and it ends with a barrier.
  /// The part does not depend on the number of threads.
  void select(const FlatMesh& mesh, const std::vector<std::uint8_t>& triangle_class,
              const std::vector<std::uint8_t>& vertex_class, int hot);
  /// Copies the whole mesh's state into the part: share `member` of `team` of it (the members together copy it all).
  void copy_in(const StepArrays& whole, int member = 0, int team = 1);
  /// Copies the part's duals and its stepped vertices' phi, xi and phi_bar back: share `member` of `team` of them.
  void copy_back(const StepArrays& whole, int member = 0, int team = 1) const;

  bool steps(int vertex) const { return local_[vertex] >= 0 && local_[vertex] < stepped_; }
  int triangle_count() const { return static_cast<int>(triangle_.size()); }
  int stepped_count() const { return stepped_; }
  int vertex_count() const { return static_cast<int>(vertex_.size()); }
  const StepArrays& arrays() const { return arrays_; }
  /// The part's vertices (its stepped ones first, then its resting ones) and triangles, as whole-mesh indices.
  const std::vector<int>& vertices() const { return vertex_; }
  const std::vector<int>& triangles() const { return triangle_; }

 private:
  // The part's own arrays, once its stepped vertices and triangles are listed (member `member` of `team`).
  void build_arrays(const FlatMesh& mesh, int member, int team);

  std::vector<int> local_;                // per vertex of the whole mesh: its index in the part, or -1
  std::vector<std::uint8_t> seed_;       // per vertex of the whole mesh: a corner of a hot triangle
  std::vector<std::uint8_t> vertex_in_;  // per vertex of the whole mesh: stepped by the part
  std::vector<std::vector<int>> member_triangles_;  // the part's triangles each team member found, in its range
  std::vector<int> member_offset_;  // where each member's vertices go in vertex_ (counts, then their prefix sums)
  std::vector<int> vertex_, triangle_;    // the part's vertices (stepped first) and triangles, whole-mesh indices
  int stepped_ = 0;
  // The copies start unwritten (copy_in writes them on the team's threads, which then read them): a zeroing resize
  // wrote them twice, the first time on one thread, where the kernel clears their fresh pages.
  UninitializedVector<TriangleVertices> local_triangle_;
  UninitializedVector<TriangleDual> record_;
  UninitializedVector<double> dual_step_;
  std::vector<int> first_, scratch_;
  UninitializedVector<int> corner_;
  UninitializedVector<double> phi_, xi_, phi_bar_, psi0_, tau_, shrink_;
  StepArrays arrays_;
};

}  // namespace curvesmooth
