#include "mesh/hilbert_order.hpp"
#include "mesh/triangulation.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <vector>

using namespace curvesmooth;

TEST_CASE("the Hilbert order visits a dyadic grid's cells one neighbour after another", "[mesh][hilbert]") {
  // The curve fills each dyadic block before it leaves it, at every level: the centres of a 2^k x 2^k grid of blocks,
  // sorted by index, are the level-k curve, whose consecutive cells share a side.
  for (int side : {2, 8, 64}) {
    INFO("side " << side);
    struct Cell {
      std::uint64_t key;
      int column, row;
    };
    std::vector<Cell> cells;
    const double width = 3.0, height = 0.75;  // a rectangle: each axis is scaled on its own
    for (int row = 0; row < side; ++row)
      for (int column = 0; column < side; ++column)
        cells.push_back({hilbert_index((column + 0.5) * width / side, (row + 0.5) * height / side, width, height),
                         column, row});
    std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.key < b.key; });
    for (std::size_t k = 1; k < cells.size(); ++k) {
      CHECK(cells[k].key > cells[k - 1].key);
      CHECK(std::abs(cells[k].column - cells[k - 1].column) + std::abs(cells[k].row - cells[k - 1].row) == 1);
    }
    CHECK(cells.front().column == 0);  // the curve starts at the origin's corner ...
    CHECK(cells.front().row == 0);
    CHECK(cells.back().row == 0);  // ... and ends at the next corner along the x side
    CHECK(cells.back().column == side - 1);
  }
}

namespace {

// The textbook conversion, one level at a time, turning the remaining coordinates at each: the reference for the
// product's table of two levels a look-up.
std::uint64_t hilbert_index_by_levels(std::uint32_t cx, std::uint32_t cy, int order) {
  std::uint64_t index = 0;
  const std::uint32_t last = (1u << order) - 1;
  for (std::uint32_t s = 1u << (order - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (cx & s) ? 1 : 0, ry = (cy & s) ? 1 : 0;
    index += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) cx = last - cx, cy = last - cy;
      std::swap(cx, cy);
    }
  }
  return index;
}

}  // namespace

TEST_CASE("the Hilbert index equals the textbook conversion level by level", "[mesh][hilbert]") {
  // Cell centres of the 2^24 grid on [0, 1]^2: every cell of a 64 x 64 corner, and pseudo-random ones all over.
  const double cells = 16777216.0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> probes;
  for (std::uint32_t x = 0; x < 64; ++x)
    for (std::uint32_t y = 0; y < 64; ++y) probes.push_back({x, y});
  std::uint64_t state = 12345;
  for (int k = 0; k < 20000; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const auto x = static_cast<std::uint32_t>(state >> 40);
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const auto y = static_cast<std::uint32_t>(state >> 40);
    probes.push_back({x, y});
  }
  probes.push_back({(1u << 24) - 1, (1u << 24) - 1});
  for (const auto& [x, y] : probes) {
    INFO("cell " << x << ", " << y);
    CHECK(hilbert_index((x + 0.5) / cells, (y + 0.5) / cells, 1.0, 1.0) == hilbert_index_by_levels(x, y, 24));
  }
}

TEST_CASE("points on the sides and outside the rectangle get the index of the nearest cell", "[mesh][hilbert]") {
  CHECK(hilbert_index(0.0, 0.0, 2.0, 1.0) == 0);
  CHECK(hilbert_index(-1.0, -5.0, 2.0, 1.0) == 0);
  CHECK(hilbert_index(2.0, 0.0, 2.0, 1.0) == hilbert_index(2.0 - 1e-12, 0.0, 2.0, 1.0));
  CHECK(hilbert_index(3.0, 2.0, 2.0, 1.0) == hilbert_index(2.0, 1.0, 2.0, 1.0));
}

TEST_CASE("the flat mesh numbers its vertices along the Hilbert curve, and the same mesh the same way", "[mesh][hilbert]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.5, 0.03);
  for (int i = 1; i < mesh.vertex_count(); ++i) {
    const Vec2 a = mesh.point[i - 1], b = mesh.point[i];
    CHECK(hilbert_index(a.x, a.y, 1.0, 0.5) <= hilbert_index(b.x, b.y, 1.0, 0.5));
  }
  const FlatMesh again = uniform_flat_mesh(1.0, 0.5, 0.03);
  CHECK(again.point.size() == mesh.point.size());
  CHECK(std::equal(mesh.point.begin(), mesh.point.end(), again.point.begin(),
                   [](const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }));
  CHECK(again.triangle == mesh.triangle);
}

TEST_CASE("hilbert_order is a permutation by index, ties within a cell by (x, y)", "[mesh][hilbert]") {
  // Three points in one cell of 2^-24 (same index) in reverse (x, y) order, and one far away first along the curve.
  const double tiny = 1e-9;
  const std::vector<Vec2> points{{0.5 + 2 * tiny, 0.5}, {0.5 + tiny, 0.5 + tiny}, {0.5 + tiny, 0.5}, {0.0, 0.0}};
  REQUIRE(hilbert_index(points[0].x, points[0].y, 1.0, 1.0) == hilbert_index(points[2].x, points[2].y, 1.0, 1.0));
  CHECK(hilbert_order(points, 1.0, 1.0) == std::vector<std::size_t>{3, 2, 1, 0});
}

TEST_CASE("hilbert_order's counting passes give what a sort by (index, x, y) gives, on any number of threads", "[mesh][hilbert]") {
  // 200 000 points, a tenth of them crowded into a few cells (many ties) and some on and beyond the sides.
  std::srand(11);
  auto uniform = [] { return static_cast<double>(std::rand()) / RAND_MAX; };
  std::vector<Vec2> points;
  for (int k = 0; k < 200000; ++k) {
    if (k % 10 == 0)
      points.push_back({0.25 + 1e-9 * (k % 7), 0.75 + 1e-9 * (k % 3) + 1e-12 * k});
    else
      points.push_back({1.2 * uniform() - 0.1, 0.6 * uniform() - 0.05});
  }
  std::vector<std::size_t> expected(points.size());
  for (std::size_t k = 0; k < expected.size(); ++k) expected[k] = k;
  std::sort(expected.begin(), expected.end(), [&](std::size_t a, std::size_t b) {
    const std::uint64_t ka = hilbert_index(points[a].x, points[a].y, 1.0, 0.5);
    const std::uint64_t kb = hilbert_index(points[b].x, points[b].y, 1.0, 0.5);
    if (ka != kb) return ka < kb;
    if (points[a].x != points[b].x) return points[a].x < points[b].x;
    if (points[a].y != points[b].y) return points[a].y < points[b].y;
    return a < b;
  });
  // On any number of threads: each pass's ranges are counted and scattered in order.
  const int team = omp_get_max_threads();
  for (const int threads : {1, 2, 3}) {
    INFO(threads << " threads");
    omp_set_num_threads(threads);
    CHECK(hilbert_order(points, 1.0, 0.5) == expected);
  }
  omp_set_num_threads(team);
}
