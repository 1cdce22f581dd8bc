#include "union_find.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

using curvesmooth::UnionFind;

TEST_CASE("UnionFind numbers its sets by their smallest elements, whatever the order of the joins", "[union_find]") {
  // 200 elements, 150 random joins, applied in three orders: the same sets, numbered the same way.
  std::mt19937 random(3);
  std::uniform_int_distribution<int> element(0, 199);
  std::vector<std::pair<int, int>> joins(150);
  for (auto& j : joins) j = {element(random), element(random)};
  std::vector<int> first;
  int first_count = 0;
  for (int order = 0; order < 3; ++order) {
    if (order == 1) std::reverse(joins.begin(), joins.end());
    if (order == 2) std::shuffle(joins.begin(), joins.end(), random);
    UnionFind sets(200);
    for (const auto& [a, b] : joins) sets.join(a, b);
    int count = 0;
    const std::vector<int> set = sets.numbered(count);
    // Numbered in the order of their smallest elements: each new number appears first at its set's smallest element.
    int next = 0;
    for (int k = 0; k < 200; ++k) {
      if (set[k] == next) ++next;
      CHECK(set[k] < next);
    }
    CHECK(next == count);
    if (order == 0) first = set, first_count = count;
    CHECK(set == first);
    CHECK(count == first_count);
  }
  // Joined elements share a set; the roots are the smallest elements.
  UnionFind sets(6);
  sets.join(4, 2);
  sets.join(5, 4);
  CHECK(sets.root(5) == 2);
  int count = 0;
  CHECK(sets.numbered(count) == std::vector<int>{0, 1, 2, 3, 2, 2});
  CHECK(count == 4);
}
