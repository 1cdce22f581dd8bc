#include "geometry/segment_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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

double squared_distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 along = b - a, from_a = p - a;
  const double t = dot(from_a, along);
  if (t <= 0.0) return dot(from_a, from_a);
  const double length2 = dot(along, along);
  if (t >= length2) return dot(p - b, p - b);
  // Inside the segment's slab: the distance to its line, |cross|^2 / |along|^2, which loses no digits
  // to a projected point's rounding.
  const double c = cross(along, from_a);
  return c * c / length2;
}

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
}

// Top down: a node holds a leaf of at most kLeafSize segments, or two children split at the median centre along
// the longer side of its centres' box. The segments (and their centres) are reordered so that each node's are
// consecutive.
void SegmentDistance::build(std::vector<Vec2>& centre) {
  struct Task {
    int node, first, count;
  };
  nodes_.reserve(2 * a_.size() / kLeafSize + 2);
  nodes_.push_back({});
  std::vector<Task> tasks{{0, 0, static_cast<int>(a_.size())}};
  std::vector<int> order;
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Node node{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), task.first, task.count};
    double cmin_x = node.min_x, cmin_y = node.min_y, cmax_x = node.max_x, cmax_y = node.max_y;
    for (int k = task.first; k < task.first + task.count; ++k) {
      node.min_x = std::min({node.min_x, a_[k].x, b_[k].x});
      node.min_y = std::min({node.min_y, a_[k].y, b_[k].y});
      node.max_x = std::max({node.max_x, a_[k].x, b_[k].x});
      node.max_y = std::max({node.max_y, a_[k].y, b_[k].y});
      cmin_x = std::min(cmin_x, centre[k].x), cmax_x = std::max(cmax_x, centre[k].x);
      cmin_y = std::min(cmin_y, centre[k].y), cmax_y = std::max(cmax_y, centre[k].y);
    }
    if (task.count > kLeafSize) {
      // Reorder the range so that its first half has the smaller centres along the split axis.
      const bool along_x = cmax_x - cmin_x >= cmax_y - cmin_y;
      order.resize(task.count);
      std::iota(order.begin(), order.end(), task.first);
      const int half = task.count / 2;
      std::nth_element(order.begin(), order.begin() + half, order.end(), [&](int i, int j) {
        return along_x ? centre[i].x < centre[j].x : centre[i].y < centre[j].y;
      });
      std::vector<Vec2> sa(task.count), sb(task.count), sc(task.count);
      for (int k = 0; k < task.count; ++k) sa[k] = a_[order[k]], sb[k] = b_[order[k]], sc[k] = centre[order[k]];
      std::copy(sa.begin(), sa.end(), a_.begin() + task.first);
      std::copy(sb.begin(), sb.end(), b_.begin() + task.first);
      std::copy(sc.begin(), sc.end(), centre.begin() + task.first);
      node.first = static_cast<int>(nodes_.size());
      node.count = 0;
      nodes_.push_back({});
      nodes_.push_back({});
      tasks.push_back({node.first + 1, task.first + half, task.count - half});
      tasks.push_back({node.first, task.first, half});
    }
    nodes_[task.node] = node;
  }
}

double SegmentDistance::within(Vec2 p, double cap, int& nearest) const {
  if (a_.empty()) return cap;
  const int segments = static_cast<int>(a_.size());
  double best = cap * cap;  // squared
  if (nearest >= 0 && nearest < segments) best = std::min(best, squared_distance_to_segment(p, a_[nearest], b_[nearest]));
  struct Entry {
    int node;
    double bound;  // squared distance to the node's box
  };
  Entry stack[kMaxDepth];
  int top = 0;
  stack[top++] = {0, 0.0};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.bound >= best) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const double d = squared_distance_to_segment(p, a_[k], b_[k]);
        if (d < best) best = d, nearest = k;
      }
      continue;
    }
    // Nearer child on top of the stack, so it is searched first and tightens `best` for the other.
    const Node& left = nodes_[node.first];
    const Node& right = nodes_[node.first + 1];
    const double to_left = squared_distance_to_box(p, left.min_x, left.min_y, left.max_x, left.max_y);
    const double to_right = squared_distance_to_box(p, right.min_x, right.min_y, right.max_x, right.max_y);
    if (to_left <= to_right) {
      if (to_right < best) stack[top++] = {node.first + 1, to_right};
      if (to_left < best) stack[top++] = {node.first, to_left};
    } else {
      if (to_left < best) stack[top++] = {node.first, to_left};
      if (to_right < best) stack[top++] = {node.first + 1, to_right};
    }
  }
  return best < cap * cap ? std::sqrt(best) : cap;
}

}  // namespace curvesmooth
