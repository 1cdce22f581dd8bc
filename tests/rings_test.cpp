// Ring nesting (geometry/rings.hpp): the row-indexed nest_rings against the pairwise scan it replaced.
#include "front/mask_boundary.hpp"
#include "geometry/rings.hpp"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

// The quadratic nest_rings as it was before issue 18, kept as the reference answer.
std::vector<int> pairwise_parents(const std::vector<Polyline>& rings) {
  const std::size_t count = rings.size();
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> box(count);
  std::vector<double> area(count);
  for (std::size_t i = 0; i < count; ++i) {
    Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const Vec2& p : rings[i]) {
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
    box[i] = b;
    area[i] = std::abs(twice_signed_area(rings[i]));
  }
  std::vector<int> parents(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 probe = 0.5 * (rings[i][0] + rings[i][1 % rings[i].size()]);
    int parent = -1;
    for (std::size_t j = 0; j < count; ++j) {
      if (j == i || area[j] <= area[i]) continue;
      const Box& b = box[j];
      if (probe.x < b.x0 || probe.x > b.x1 || probe.y < b.y0 || probe.y > b.y1) continue;
      if (!point_in_ring(probe, rings[j])) continue;
      if (parent < 0 || area[j] < area[parent]) parent = static_cast<int>(j);
    }
    parents[i] = parent;
  }
  return parents;
}

void check_same_nesting(const std::vector<Polyline>& rings) {
  const std::vector<Contour> contours = nest_rings(rings, 2.0);
  const std::vector<int> expected = pairwise_parents(rings);
  REQUIRE(contours.size() == rings.size());
  int differ = 0;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    differ += contours[i].parent != expected[i];
    differ += contours[i].hole != (twice_signed_area(rings[i]) < 0.0);
    differ += contours[i].points.size() != rings[i].size();
  }
  CHECK(differ == 0);
}

// A polygonized circle with n vertices, counter-clockwise (outer) or clockwise (hole), rotated by phase.
Polyline circle(Vec2 centre, double radius, int n, bool outer, double phase) {
  Polyline ring;
  for (int k = 0; k < n; ++k) {
    const double t = phase + (outer ? 1 : -1) * 2.0 * M_PI * k / n;
    ring.push_back({centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)});
  }
  return ring;
}

}  // namespace

TEST_CASE("ring nesting gives the pairwise scan's parents on the boundaries of random masks", "[geometry][nesting]") {
  std::mt19937 random(18);
  for (const double density : {0.2, 0.5, 0.8}) {
    for (const int cell : {1, 3}) {  // single noisy pixels, and blocks that touch at corners
      INFO("density " << density << ", cell " << cell);
      cv::Mat small(96 / cell, 96 / cell, CV_8UC1);
      std::bernoulli_distribution on(density);
      for (int r = 0; r < small.rows; ++r)
        for (int c = 0; c < small.cols; ++c) small.at<unsigned char>(r, c) = on(random) ? 255 : 0;
      cv::Mat mask;
      cv::resize(small, mask, {96, 96}, 0, 0, cv::INTER_NEAREST);
      std::vector<Polyline> rings = mask_boundary(mask);
      REQUIRE(rings.size() > 20);
      check_same_nesting(rings);
      std::shuffle(rings.begin(), rings.end(), random);  // the answer may not depend on the order
      check_same_nesting(rings);
    }
  }
}

TEST_CASE("ring nesting gives the pairwise scan's parents on random nested circles", "[geometry][nesting]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    INFO("trial " << trial);
    std::vector<Polyline> rings;
    // Groups of concentric circles in the cells of a grid, alternating outer and hole, each with its own
    // vertex count and phase, so edges and probes fall at general positions; some cells are empty.
    const int grid = 1 + trial % 6;
    for (int gy = 0; gy < grid; ++gy)
      for (int gx = 0; gx < grid; ++gx) {
        const int depth = static_cast<int>(unit(random) * 5);
        const Vec2 centre{gx + 0.5 + 0.1 * (unit(random) - 0.5), gy + 0.5 + 0.1 * (unit(random) - 0.5)};
        for (int d = 0; d < depth; ++d)
          rings.push_back(circle(centre, 0.45 - 0.08 * d, 3 + static_cast<int>(unit(random) * 60), d % 2 == 0,
                                 unit(random) * 6.3));
      }
    rings.push_back(circle({grid / 2.0, grid / 2.0}, grid, 200, true, 0.1));  // around all of them
    std::shuffle(rings.begin(), rings.end(), random);
    check_same_nesting(rings);
  }
}
