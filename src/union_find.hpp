#pragma once
#include <algorithm>
#include <vector>

namespace curvesmooth {

/// Sets of 0 .. n - 1 joined two elements at a time. A set's root is always its smallest element (a join keeps the
/// smaller root), so numbering the sets by their roots numbers them in the order of their smallest elements: the
/// same numbers whatever the order of the joins.
class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<std::size_t>(n)) {
    for (int k = 0; k < n; ++k) parent_[k] = k;
  }

  /// k's root, halving the path on the way.
  int root(int k) {
    while (parent_[k] != k) k = parent_[k] = parent_[parent_[k]];
    return k;
  }

  void join(int a, int b) {
    const int ra = root(a), rb = root(b);
    if (ra != rb) parent_[std::max(ra, rb)] = std::min(ra, rb);
  }

  /// Each element's set, numbered 0 .. count - 1 in the order of the sets' smallest elements.
  std::vector<int> numbered(int& count) {
    const int n = static_cast<int>(parent_.size());
    std::vector<int> set(static_cast<std::size_t>(n)), number(static_cast<std::size_t>(n), -1);
    count = 0;
    for (int k = 0; k < n; ++k) {
      const int r = root(k);
      if (number[r] < 0) number[r] = count++;
      set[k] = number[r];
    }
    return set;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace curvesmooth
