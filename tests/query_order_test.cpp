#include "geometry/query_order.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace curvesmooth;

TEST_CASE("query order is a permutation that keeps consecutive points close", "[geometry]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec2> points(20000);
  for (Vec2& p : points) p = {unit(random), 0.5 * unit(random)};
  std::sort(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  const std::vector<int> order = query_order(points);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < static_cast<int>(sorted.size()); ++k) REQUIRE(sorted[k] == k);
  // 64 points a cell of side sqrt(0.5 * 64 / 20000) = 0.04, rows alternately reversed, so consecutive cells
  // share a side and a step is at most sqrt(5) cells; in (x, y) order the next point is anywhere in y.
  const double cell = std::sqrt(0.5 * 64.0 / 20000.0);
  double ordered = 0.0, lexicographic = 0.0;
  int long_steps = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double step = distance(points[order[k]], points[order[k - 1]]);
    ordered += step;
    lexicographic += distance(points[k], points[k - 1]);
    if (step > std::sqrt(5.0) * cell) ++long_steps;
  }
  CHECK(long_steps == 0);
  CHECK(ordered < 0.2 * lexicographic);
}

TEST_CASE("query order is stable and takes empty, single and non-finite inputs", "[geometry]") {
  CHECK(query_order({}).empty());
  CHECK(query_order({{0.3, 0.3}}) == std::vector<int>{0});
  const std::vector<Vec2> same(5, Vec2{1.0, 1.0});
  CHECK(query_order(same) == std::vector<int>{0, 1, 2, 3, 4});  // one cell: the input's order
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<int> order = query_order({{0.0, 0.0}, {nan, 1.0}, {1.0, 1.0}, {-1e308, 1e308}, {1e308, -1e308}});
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == std::vector<int>{0, 1, 2, 3, 4});  // an infinite extent: one cell
  CHECK(query_order({{nan, nan}, {0.2, 0.1}, {0.1, 0.2}}).size() == 3);  // a non-finite first point
  CHECK(query_order({{nan, nan}, {nan, 0.0}}) == std::vector<int>{0, 1});  // no finite point: one cell
}
