#include "geometry/segment_distance.hpp"

#include "bucket_table.hpp"
#include "geometry/cell_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <utility>

#include <omp.h>

namespace curvesmooth {

namespace {
constexpr int kLeafSize = 4;
constexpr int kMaxDepth = 128;  // the median split halves every level: 2^64 segments would fit

double squared_distance_to_box(Vec2 p, double min_x, double min_y, double max_x, double max_y) {
  const double dx = std::max({min_x - p.x, 0.0, p.x - max_x});
  const double dy = std::max({min_y - p.y, 0.0, p.y - max_y});
  return dx * dx + dy * dy;
}
}  // namespace


SegmentDistance::SegmentDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].x == b[k].x && a[k].y == b[k].y) continue;
    a_.push_back(a[k]);
    b_.push_back(b[k]);
  }
  if (a_.empty()) return;
  std::vector<Vec2> centre(a_.size());
  for (std::size_t k = 0; k < a_.size(); ++k) centre[k] = 0.5 * (a_[k] + b_[k]);
  build(centre);
  margin_ = 1e-9 * std::max(nodes_[0].max_x - nodes_[0].min_x, nodes_[0].max_y - nodes_[0].min_y);
  build_grid();
}

// Cells of at least twice the mean segment length, and no more cells than 16 per segment: an occupied cell
// then lists a few segments, and the grid's memory follows the segments, not the extent. Each segment is listed in
// the cells its piece within each column of cells meets (the y-range of that piece, widened by a margin far above
// its rounding), so a long oblique segment costs the cells it crosses, not its bounding box. The listed segments'
// ends are copied in the listing's order, so that a cell's search reads one run of memory (CPU time, alternated
// runs: the labels 11.4 -> 10.7 s, scene-2048 0.47 -> 0.44 s; the tile's peak +6 MB).
void SegmentDistance::build_grid() {
  const Node& root = nodes_[0];
  const double width = root.max_x - root.min_x, height = root.max_y - root.min_y;
  const double segments = static_cast<double>(a_.size());
  double length = 0.0;
  for (std::size_t k = 0; k < a_.size(); ++k) length += std::sqrt(dot(b_[k] - a_[k], b_[k] - a_[k]));
  cell_ = std::max(2.0 * length / segments, std::sqrt(width * height / (16.0 * segments)));
  // No grid for an extent or a length that is not finite (extreme coordinates overflow): the tree only.
  if (!(cell_ > 0.0) || !std::isfinite(cell_) || !std::isfinite(width) || !std::isfinite(height)) return;
  // At most 16 n cells inside the extent, and n / 2 + 1 along a side (the extent is no longer than the segments
  // together): with the cells cut at the sides, under 17 n + 1 in all.
  if ((width / cell_ + 1.0) * (height / cell_ + 1.0) > 17.0 * segments + 1.0) return;  // (rounding): the tree only
  cell_inverse_ = 1.0 / cell_;
  grid_x0_ = root.min_x, grid_y0_ = root.min_y;
  columns_ = static_cast<int>(width * cell_inverse_) + 1;
  rows_ = static_cast<int>(height * cell_inverse_) + 1;
  const double margin = margin_;
  auto column_of = [&](double x) { return clamped_cell((x - grid_x0_) * cell_inverse_, columns_); };
  auto row_of = [&](double y) { return clamped_cell((y - grid_y0_) * cell_inverse_, rows_); };
  // Calls visit(cell) for every cell segment k is listed in.
  auto for_cells_of = [&](std::size_t k, auto&& visit) {
    const Vec2 a = a_[k], b = b_[k];
    const int first_column = column_of(std::min(a.x, b.x) - margin), last_column = column_of(std::max(a.x, b.x) + margin);
    for (int column = first_column; column <= last_column; ++column) {
      double low = std::min(a.y, b.y), high = std::max(a.y, b.y);
      if (first_column != last_column && a.x != b.x) {  // the segment's piece over this column's x-interval
        const double x0 = std::max(std::min(a.x, b.x), grid_x0_ + column * cell_);
        const double x1 = std::min(std::max(a.x, b.x), grid_x0_ + (column + 1) * cell_);
        const double slope = (b.y - a.y) / (b.x - a.x);
        const double y0 = a.y + slope * (x0 - a.x), y1 = a.y + slope * (x1 - a.x);
        if (std::isfinite(y0) && std::isfinite(y1))  // else (a slope that overflows) the whole y-range
          low = std::max(low, std::min(y0, y1)), high = std::min(high, std::max(y0, y1));
      }
      for (int row = row_of(low - margin), last_row = row_of(high + margin); row <= last_row; ++row)
        visit(row * columns_ + column);
    }
  };
  BucketTable<int> cells = bucket_table<int>(columns_ * rows_, static_cast<int>(a_.size()), [&](int k, auto&& add) {
    for_cells_of(k, [&](int cell) { add(cell, k); });
  });
  cell_first_ = std::move(cells.first);
  cell_segment_ = std::move(cells.entries);
  cell_a_.resize(cell_segment_.size());
  cell_b_.resize(cell_segment_.size());
  for (std::size_t e = 0; e < cell_segment_.size(); ++e) cell_a_[e] = a_[cell_segment_[e]], cell_b_[e] = b_[cell_segment_[e]];
  occupied_.assign((cell_first_.size() - 1 + 63) / 64, 0);
  for (std::size_t c = 0; c + 1 < cell_first_.size(); ++c)
    if (cell_first_[c + 1] > cell_first_[c]) occupied_[c / 64] |= std::uint64_t{1} << (c % 64);
  grid_reach2_ = 25.0 * cell_ * cell_;  // at most 11 x 11 cells; farther searches descend the tree
}

double SegmentDistance::padded_reach(double squared) const { return std::sqrt(squared) * (1.0 + 1e-9) + margin_; }

double SegmentDistance::padded_limit(double squared) const {
  const double reach = padded_reach(squared);
  return reach * reach;
}

double SegmentDistance::grid_search(Vec2 p, double best, int& nearest) const {
  const double reach = padded_reach(best);
  const double left = (p.x - reach - grid_x0_) * cell_inverse_, right = (p.x + reach - grid_x0_) * cell_inverse_;
  const double bottom = (p.y - reach - grid_y0_) * cell_inverse_, top = (p.y + reach - grid_y0_) * cell_inverse_;
  if (right < 0.0 || top < 0.0 || left >= columns_ || bottom >= rows_) return best;  // no cell: no segment near
  const int first_column = clamped_cell(left, columns_), last_column = clamped_cell(right, columns_);
  const int first_row = clamped_cell(bottom, rows_), last_row = clamped_cell(top, rows_);
  const auto search_cell = [&](int cell) {
    for (int e = cell_first_[cell]; e < cell_first_[cell + 1]; ++e) {
      const double d = squared_distance_to_segment(p, cell_a_[e], cell_b_[e]);
      if (d < best) best = d, nearest = cell_segment_[e];
    }
  };
  // The cell holding p first, where the nearest segment usually is; then the others in the square, each skipped
  // when its box lies beyond the radius the best value so far leaves.
  const int home_column = std::clamp(clamped_cell((p.x - grid_x0_) * cell_inverse_, columns_), first_column, last_column);
  const int home_row = std::clamp(clamped_cell((p.y - grid_y0_) * cell_inverse_, rows_), first_row, last_row);
  search_cell(home_row * columns_ + home_column);
  // Only the cells that list a segment, read off the occupancy bits of each row's span (most of the square is
  // empty: the disk within the best distance holds no segment): the same cells in the same order as reading all.
  double limit = padded_limit(best);
  for (int row = first_row; row <= last_row; ++row) {
    const double y0 = grid_y0_ + row * cell_;
    const std::size_t row_start = static_cast<std::size_t>(row) * columns_;
    const std::size_t begin = row_start + first_column, end = row_start + last_column + 1;  // cells [begin, end)
    for (std::size_t word = begin / 64; word * 64 < end; ++word) {
      std::uint64_t bits = occupied_[word];
      if (word == begin / 64) bits &= ~std::uint64_t{0} << (begin % 64);
      if ((word + 1) * 64 > end) bits &= ~std::uint64_t{0} >> (64 - (end - word * 64));
      while (bits != 0) {
        const std::size_t cell = word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        bits &= bits - 1;
        const int column = static_cast<int>(cell - row_start);
        if (row == home_row && column == home_column) continue;
        const double x0 = grid_x0_ + column * cell_;
        if (squared_distance_to_box(p, x0, y0, x0 + cell_, y0 + cell_) > limit) continue;
        const double before = best;
        search_cell(static_cast<int>(cell));
        if (best < before) limit = padded_limit(best);
      }
    }
  }
  return best;
}

// Top down: a node holds a leaf of at most kLeafSize segments, or two children split at the median centre along
// the longer side of its centres' box. The nodes are numbered in depth-first order, each inner node's two children
// a pair at 1 + 2 p, p its rank among the inner nodes in that order; since a range's split depends on its
// segments alone, the numbers follow from the counts, and large subtrees are built as tasks on all threads with
// the same result. The segments are reordered, once at the end, so that each node's are consecutive; until then
// the nodes split ranges of one permutation in place.
void SegmentDistance::build(const std::vector<Vec2>& centre) {
  const int n = static_cast<int>(a_.size());
  // Inner nodes of a subtree of `count` segments, listed for every count the halvings reach (at most two a level)
  // before the build, which only reads the list.
  std::vector<std::pair<int, int>> inner_of;  // (count, inner nodes)
  const auto inner_nodes = [&](int count) {
    if (count <= kLeafSize) return 0;
    for (const auto& [c, value] : inner_of)
      if (c == count) return value;
    return -1;  // not listed yet
  };
  const std::function<int(int)> list_inner = [&](int count) -> int {
    const int known = inner_nodes(count);
    if (known >= 0) return known;
    const int value = 1 + list_inner(count / 2) + list_inner(count - count / 2);
    inner_of.push_back({count, value});
    return value;
  };
  nodes_.assign(1 + 2 * static_cast<std::size_t>(list_inner(n)), Node{});
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  constexpr int kTaskSegments = 1 << 14;  // smaller subtrees on the thread that reached them
  const std::function<void(int, int, int, int)> build_node = [&](int id, int rank, int first, int count) {
    Node node{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), first, count};
    double cmin_x = node.min_x, cmin_y = node.min_y, cmax_x = node.max_x, cmax_y = node.max_y;
    for (int k = first; k < first + count; ++k) {
      const int s = order[k];
      node.min_x = std::min({node.min_x, a_[s].x, b_[s].x});
      node.min_y = std::min({node.min_y, a_[s].y, b_[s].y});
      node.max_x = std::max({node.max_x, a_[s].x, b_[s].x});
      node.max_y = std::max({node.max_y, a_[s].y, b_[s].y});
      cmin_x = std::min(cmin_x, centre[s].x), cmax_x = std::max(cmax_x, centre[s].x);
      cmin_y = std::min(cmin_y, centre[s].y), cmax_y = std::max(cmax_y, centre[s].y);
    }
    if (count > kLeafSize) {
      // The range's first half gets the smaller centres along the split axis.
      const bool along_x = cmax_x - cmin_x >= cmax_y - cmin_y;
      const int half = count / 2;
      const auto begin = order.begin() + first;
      std::nth_element(begin, begin + half, begin + count, [&](int i, int j) {
        return along_x ? centre[i].x < centre[j].x : centre[i].y < centre[j].y;
      });
      node.first = 1 + 2 * rank;
      node.count = 0;
      const int right_rank = rank + 1 + inner_nodes(half);
      if (count > kTaskSegments) {
#pragma omp task default(shared) firstprivate(node, rank, first, half)
        build_node(node.first, rank + 1, first, half);
        build_node(node.first + 1, right_rank, first + half, count - half);
#pragma omp taskwait
      } else {  // no task at all: even an undeferred one costs a call into the runtime (a crop's tree: most of it)
        build_node(node.first, rank + 1, first, half);
        build_node(node.first + 1, right_rank, first + half, count - half);
      }
    }
    nodes_[id] = node;
  };
  if (n > kTaskSegments) {
#pragma omp parallel
#pragma omp single
    build_node(0, 0, 0, n);
  } else {
    build_node(0, 0, 0, n);
  }
  std::vector<Vec2> a(a_.size()), b(b_.size());
  if (n > kTaskSegments) {
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n; ++k) a[k] = a_[order[k]], b[k] = b_[order[k]];
  } else {
    for (int k = 0; k < n; ++k) a[k] = a_[order[k]], b[k] = b_[order[k]];
  }
  a_.swap(a);
  b_.swap(b);
}

double SegmentDistance::within(Vec2 p, double cap, int& nearest) const {
  if (a_.empty()) return cap;
  const int segments = static_cast<int>(a_.size());
  double best = cap * cap;  // squared
  if (nearest >= 0 && nearest < segments) best = std::min(best, squared_distance_to_segment(p, a_[nearest], b_[nearest]));
  if (best <= grid_reach2_) {
    best = grid_search(p, best, nearest);
    return best < cap * cap ? std::sqrt(best) : cap;
  }
  struct Entry {
    int node;
    double bound;  // squared distance to the node's box
  };
  // Nodes are skipped only beyond the padded reach of `best`, so that the answer is the formula's minimum over
  // every segment.
  double limit = padded_limit(best);
  Entry stack[kMaxDepth];
  int top = 0;
  stack[top++] = {0, 0.0};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.bound > limit) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const double d = squared_distance_to_segment(p, a_[k], b_[k]);
        if (d < best) best = d, nearest = k, limit = padded_limit(best);
      }
      continue;
    }
    // Nearer child on top of the stack, so it is searched first and tightens `best` for the other.
    const Node& left = nodes_[node.first];
    const Node& right = nodes_[node.first + 1];
    const double to_left = squared_distance_to_box(p, left.min_x, left.min_y, left.max_x, left.max_y);
    const double to_right = squared_distance_to_box(p, right.min_x, right.min_y, right.max_x, right.max_y);
    if (to_left <= to_right) {
      if (to_right <= limit) stack[top++] = {node.first + 1, to_right};
      if (to_left <= limit) stack[top++] = {node.first, to_left};
    } else {
      if (to_left <= limit) stack[top++] = {node.first, to_left};
      if (to_right <= limit) stack[top++] = {node.first + 1, to_right};
    }
  }
  return best < cap * cap ? std::sqrt(best) : cap;
}

std::vector<double> distances_within(const SegmentDistance& segments, const std::vector<Vec2>& points,
                                     const std::vector<double>* cap, const std::vector<int>& order) {
  std::vector<double> d(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel
  {
    int nearest = -1;
#pragma omp for schedule(static)
    for (long k = 0; k < n; ++k) {
      const int i = order[k];
      d[i] = segments.within(points[i], cap ? (*cap)[i] : std::numeric_limits<double>::infinity(), nearest);
    }
  }
  return d;
}

namespace {
// The largest of max(d(u), d(v)) + |u - v| / 2 over the segments u -> v, d the distance to `other`; NaN when a term is
// (a non-finite end), so that no bound is claimed then.
double farthest_segment(const std::vector<Vec2>& from, const std::vector<Vec2>& to, const SegmentDistance& other) {
  const auto take = [](double& worst, double term) {
    if (!std::isnan(worst) && !(term <= worst)) worst = term;  // a NaN, once taken, stays
  };
  const long n = static_cast<long>(from.size());
  std::vector<double> worst_of(static_cast<std::size_t>(omp_get_max_threads()), 0.0);
#pragma omp parallel
  {
    double worst = 0.0;
    int nearest = -1;  // the segments come in chains: the last answer bounds the next search
#pragma omp for schedule(static)
    for (long k = 0; k < n; ++k)
      take(worst, std::max(other(from[k], nearest), other(to[k], nearest)) + 0.5 * distance(from[k], to[k]));
    worst_of[omp_get_thread_num()] = worst;
  }
  double worst = 0.0;
  for (const double w : worst_of) take(worst, w);
  return worst;
}
}  // namespace

double hausdorff_bound(const SegmentDistance& to_a, const std::vector<Vec2>& a_from, const std::vector<Vec2>& a_to,
                       const SegmentDistance& to_b, const std::vector<Vec2>& b_from, const std::vector<Vec2>& b_to) {
  if (to_a.empty() || to_b.empty()) return std::numeric_limits<double>::infinity();
  return std::max(farthest_segment(a_from, a_to, to_b), farthest_segment(b_from, b_to, to_a));
}

}  // namespace curvesmooth
