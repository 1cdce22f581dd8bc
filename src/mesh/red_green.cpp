#include "mesh/red_green.hpp"

#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include <omp.h>

namespace curvesmooth {

namespace {

// One triangle of the refinement tree, counter-clockwise. Edge i joins v[i] to v[i + 1]. A red split puts the
// midpoints m_i of the edges in child 3 = (m0, m1, m2) and makes the corner children c0 = (v0, m0, m2),
// c1 = (m0, v1, m1), c2 = (m2, m1, v2): the first half of edge i is edge i of child i, its second half edge i of
// child i + 1.
struct Node {
  std::array<int, 3> v;
  // Across edge i: the triangle of the same level holding it, or, while that one is not made, the coarser leaf
  // whose edge holds it; -1 on the rectangle's sides.
  std::array<int, 3> across{{-1, -1, -1}};
  int child = -1;  // the first of its four children (consecutive), -1 for a leaf
  int level = 0;
};

class Refinement {
 public:
  Refinement(const FlatMesh& coarse, const std::vector<double>& size, const std::vector<double>& psi0)
      : point_(coarse.point), size_(size), psi0_(psi0) {
    node_.reserve(4 * coarse.triangle.size());
    std::map<std::pair<int, int>, int> edge_owner;  // (a, b) -> the triangle with edge a -> b; small: the coarse mesh
    for (int t = 0; t < coarse.triangle_count(); ++t) {
      Node node;
      for (int k = 0; k < 3; ++k) node.v[k] = coarse.triangle[t][k];
      node_.push_back(node);
      for (int k = 0; k < 3; ++k) edge_owner[{node.v[k], node.v[(k + 1) % 3]}] = t;
    }
    for (int t = 0; t < coarse.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        const auto other = edge_owner.find({node_[t].v[(k + 1) % 3], node_[t].v[k]});
        if (other != edge_owner.end()) node_[t].across[k] = other->second;
      }
  }

  // Splits, pass after pass, every leaf whose edges are all long, and computes the new midpoints' psi0 and size
  // after each pass (the next one judges the children with them). False when the vertices went over vertex_cap.
  bool refine(const SizeField& field, double vertex_cap) {
    // A verdict reads the node's corners and their sizes, which no split changes: a block of the pass's nodes is
    // judged on all threads, then split in order (a node split by a finer neighbour before its turn is skipped, as
    // before). Blocks small enough to stay in cache between the two.
    constexpr long kBlock = 1 << 15;
    std::vector<char> wanted(kBlock);
    int judged_from = 0;
    while (judged_from < static_cast<int>(node_.size())) {
      const int judged_to = static_cast<int>(node_.size());
      for (long block = judged_from; block < judged_to; block += kBlock) {
        const long count = std::min<long>(kBlock, judged_to - block);
        const auto judge = [&](long k) { wanted[k] = node_[block + k].child < 0 && splits(node_[block + k]); };
        if (count < kBlock) {  // a crop's passes: no region, which costs a call into the runtime even inactive
          for (long k = 0; k < count; ++k) judge(k);
        } else {
#pragma omp parallel for schedule(static)
          for (long k = 0; k < count; ++k) judge(k);
        }
        for (long k = 0; k < count; ++k) {
          if (wanted[k] && node_[block + k].child < 0) split(static_cast<int>(block + k));
          // Within the pass too: one pass can double the vertices (and the tree four times over).
          if (static_cast<double>(point_.size()) > vertex_cap) return false;
        }
      }
      judged_from = judged_to;
      evaluate_new_points(field);
    }
    return true;
  }

  // The leaves, each closed around the midpoints on its edges (green), as triangles of the final mesh, in the
  // leaves' order. On a team the nodes go in contiguous chunks, one a thread: a first region counts each chunk's
  // triangles, the array is made between the regions (on the calling thread, whose heap then holds it, and where
  // an allocation's failure is an exception, which may not leave a region), and a second closes each chunk from its
  // offset.
  std::vector<TriangleVertices> conforming_triangles() const {
    const long nodes = static_cast<long>(node_.size());
    std::vector<TriangleVertices> triangles;
    const long chunks = omp_in_parallel() || nodes <= (1 << 15) ? 1 : omp_get_max_threads();
    if (chunks == 1) {
      triangles.reserve(node_.size());
      for (const Node& node : node_)
        if (node.child < 0) close_leaf(node, [&](const TriangleVertices& t) { triangles.push_back(t); });
      return triangles;
    }
    const auto chunk_begin = [&](long chunk) { return nodes * chunk / chunks; };
    std::vector<long> offset(chunks + 1, 0);
#pragma omp parallel for schedule(static)
    for (long chunk = 0; chunk < chunks; ++chunk) {
      long count = 0;
      for (long t = chunk_begin(chunk), end = chunk_begin(chunk + 1); t < end; ++t)
        if (node_[t].child < 0) {
          std::array<int, 3> mid;
          count += 1 + hanging_midpoints(node_[t], mid);
        }
      offset[chunk + 1] = count;
    }
    for (long chunk = 0; chunk < chunks; ++chunk) offset[chunk + 1] += offset[chunk];
    triangles.resize(offset[chunks]);
#pragma omp parallel for schedule(static)
    for (long chunk = 0; chunk < chunks; ++chunk) {
      TriangleVertices* out = triangles.data() + offset[chunk];
      for (long t = chunk_begin(chunk), end = chunk_begin(chunk + 1); t < end; ++t)
        if (node_[t].child < 0) close_leaf(node_[t], [&](const TriangleVertices& triangle) { *out++ = triangle; });
    }
    return triangles;
  }

  std::vector<Vec2> point_;
  std::vector<double> size_, psi0_;

 private:
  static int edge_of(const Node& node, int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (node.v[k] == a && node.v[(k + 1) % 3] == b) return k;
    return -1;
  }

  // Split when every edge is longer than sqrt(2) of its sizes times the triangle's shortest-to-longest side ratio
  // (red children have their parent's shape, so the ratio is the coarse triangle's). Where the sizes are uniform
  // (the finest band) that is REFINE's rule, no edge left longer than sqrt(2) of its size, on any lattice: a
  // 2048 px image's triangles have sides within 0.1 % of each other, a 1 px high strip's 2 x 1 px ones not. In
  // the graded layers around the band the sizes differ along the triangle, and this follows the coarser edges:
  // splitting at the first long edge also split the two short ones and made 27 % more vertices than REFINE with
  // its contractions (BENCHMARKS.md, session 18).
  bool splits(const Node& node) const {
    std::array<double, 3> length;
    for (int k = 0; k < 3; ++k) length[k] = distance(point_[node.v[k]], point_[node.v[(k + 1) % 3]]);
    const double shape =
        *std::min_element(length.begin(), length.end()) / *std::max_element(length.begin(), length.end());
    for (int k = 0; k < 3; ++k) {
      const int a = node.v[k], b = node.v[(k + 1) % 3];
      if (!normalized_length_exceeds(length[k], size_[a], size_[b], std::sqrt(2.0) * shape)) return false;
    }
    return true;
  }

  // The midpoints the leaf's finer neighbours put on its edges (-1 on an edge without one), and how many there are:
  // close_leaf makes one triangle more than that.
  int hanging_midpoints(const Node& node, std::array<int, 3>& mid) const {
    int hanging = 0;
    for (int i = 0; i < 3; ++i) {
      mid[i] = hanging_midpoint(node, i);
      hanging += mid[i] >= 0;
    }
    return hanging;
  }

  // Calls emit(triangle) for each of the leaf's triangles, closed around the midpoints its finer neighbours put on
  // its edges.
  template <class Emit>
  void close_leaf(const Node& node, Emit emit) const {
    std::array<int, 3> mid;
    const int hanging = hanging_midpoints(node, mid);
    if (hanging == 0) {
      emit({node.v[0], node.v[1], node.v[2]});
    } else if (hanging == 3) {
      emit({node.v[0], mid[0], mid[2]});
      emit({mid[0], node.v[1], mid[1]});
      emit({mid[2], mid[1], node.v[2]});
      emit({mid[0], mid[1], mid[2]});
    } else if (hanging == 1) {
      const int i = mid[0] >= 0 ? 0 : mid[1] >= 0 ? 1 : 2;  // the edge v[i] -> v[i + 1] holds m
      const int a = node.v[i], b = node.v[(i + 1) % 3], c = node.v[(i + 2) % 3];
      emit({a, mid[i], c});
      emit({mid[i], b, c});
    } else {
      const int plain = mid[0] < 0 ? 0 : mid[1] < 0 ? 1 : 2;  // the edge without a midpoint
      // Rotated so that the plain edge is b -> c: midpoints on a -> b (mab) and c -> a (mca).
      const int b = node.v[plain], c = node.v[(plain + 1) % 3], a = node.v[(plain + 2) % 3];
      const int mab = mid[(plain + 2) % 3], mca = mid[(plain + 1) % 3];
      emit({a, mab, mca});
      // The quad mab, b, c, mca by its shorter diagonal.
      if (distance(point_[mab], point_[c]) <= distance(point_[b], point_[mca])) {
        emit({mab, b, c});
        emit({mab, c, mca});
      } else {
        emit({mab, b, mca});
        emit({b, c, mca});
      }
    }
  }

  // The midpoint of edge i made by the split neighbour of the same level across it, or -1.
  int hanging_midpoint(const Node& node, int i) const {
    const int n = node.across[i];
    if (n < 0 || node_[n].level != node.level || node_[n].child < 0) return -1;
    const int j = edge_of(node_[n], node.v[(i + 1) % 3], node.v[i]);
    return node_[node_[n].child + 3].v[j];
  }

  void split(int t) {
    if (node_[t].child >= 0) return;
    // 1-irregular: a coarser neighbour is split first, which links its children to this triangle.
    for (int i = 0; i < 3; ++i) {
      const int n = node_[t].across[i];
      if (n >= 0 && node_[n].level < node_[t].level) split(n);
    }
    const Node parent = node_[t];  // a copy: node_ grows below
    std::array<int, 3> mid;
    for (int i = 0; i < 3; ++i) {
      mid[i] = hanging_midpoint(parent, i);
      if (mid[i] >= 0) continue;
      const Vec2 a = point_[parent.v[i]], b = point_[parent.v[(i + 1) % 3]];
      mid[i] = static_cast<int>(point_.size());
      point_.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
      size_.push_back(0.0);
      psi0_.push_back(0.0);
      new_points_.push_back(mid[i]);
    }
    const int c = static_cast<int>(node_.size());
    const int level = parent.level + 1;
    node_.push_back({{parent.v[0], mid[0], mid[2]}, {-1, c + 3, -1}, -1, level});
    node_.push_back({{mid[0], parent.v[1], mid[1]}, {-1, -1, c + 3}, -1, level});
    node_.push_back({{mid[2], mid[1], parent.v[2]}, {c + 3, -1, -1}, -1, level});
    node_.push_back({{mid[0], mid[1], mid[2]}, {c + 1, c + 2, c}, -1, level});
    node_[t].child = c;
    for (int i = 0; i < 3; ++i) {
      const int first = c + i, second = c + (i + 1) % 3;  // the children along edge i
      const int n = parent.across[i];
      if (n >= 0 && node_[n].level == parent.level && node_[n].child >= 0) {
        // The neighbour is split too: its children along the edge are this one's neighbours.
        const int j = edge_of(node_[n], parent.v[(i + 1) % 3], parent.v[i]);
        const int their_first = node_[n].child + j, their_second = node_[n].child + (j + 1) % 3;
        node_[first].across[i] = their_second, node_[their_second].across[j] = first;
        node_[second].across[i] = their_first, node_[their_first].across[j] = second;
      } else {
        node_[first].across[i] = n, node_[second].across[i] = n;  // coarser until n is split
      }
    }
  }

  void evaluate_new_points(const SizeField& field) {
    if (new_points_.empty()) return;
    std::vector<Vec2> points;
    points.reserve(new_points_.size());
    for (int k : new_points_) points.push_back(point_[k]);
    std::vector<double> psi0, size;
    field(points, psi0, size);
    for (std::size_t k = 0; k < new_points_.size(); ++k)
      psi0_[new_points_[k]] = psi0[k], size_[new_points_[k]] = size[k];
    new_points_.clear();
  }

  std::vector<Node> node_;
  std::vector<int> new_points_;  // made since the last evaluation
};

}  // namespace

GradedMesh red_green_refine(const FlatMesh& coarse, const std::vector<double>& size, const std::vector<double>& psi0,
                            const SizeField& field, double vertex_cap) {
  Refinement refinement(coarse, size, psi0);
  GradedMesh graded;
  if (!refinement.refine(field, vertex_cap)) {
    graded.over_budget = true;
    return graded;
  }
  std::vector<std::size_t> order;
  graded.mesh = canonical_flat_mesh(coarse.width, coarse.height, refinement.point_,
                                    refinement.conforming_triangles(), order);
  graded.size.resize(order.size());
  graded.psi0.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    graded.size[i] = refinement.size_[order[i]], graded.psi0[i] = refinement.psi0_[order[i]];
  return graded;
}

double vertices_asked_for(const FlatMesh& mesh, const std::vector<double>& size) {
  double total = 0.0;
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) total += equilateral_vertices(mesh.area[t] / 3.0, size[mesh.triangle[t][k]]);
  return total;
}

}  // namespace curvesmooth
