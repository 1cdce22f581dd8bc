#include "geometry/segment_distance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <omp.h>

using namespace curvesmooth;

namespace {
// The distance to a segment by the projected point, written independently of the library's formula, in
// long double.
long double reference_distance(Vec2 p, Vec2 a, Vec2 b) {
  const long double ax = a.x, ay = a.y, sx = static_cast<long double>(b.x) - ax, sy = static_cast<long double>(b.y) - ay;
  long double t = ((p.x - ax) * sx + (p.y - ay) * sy) / (sx * sx + sy * sy);
  t = std::min<long double>(1.0L, std::max<long double>(0.0L, t));
  return std::hypot(static_cast<long double>(p.x) - (ax + t * sx), static_cast<long double>(p.y) - (ay + t * sy));
}
}  // namespace

TEST_CASE("the tree's distance is the minimum over all segments, to rounding", "[distance]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-0.2, 1.2), step(-0.02, 0.02);
  for (int segments : {1, 3, 4, 5, 17, 1000}) {
    // A random walk (as rings are) and a few long segments across it.
    std::vector<Vec2> a, b;
    Vec2 at{coordinate(random), coordinate(random)};
    for (int k = 0; k < segments; ++k) {
      const Vec2 next = k % 50 == 7 ? Vec2{coordinate(random), coordinate(random)} : at + Vec2{step(random), step(random)};
      a.push_back(at);
      b.push_back(next);
      at = next;
    }
    const SegmentDistance tree(a, b);
    int previous_nearest = -1;
    for (int q = 0; q < 3000; ++q) {
      const Vec2 p{coordinate(random), coordinate(random)};
      double brute = std::numeric_limits<double>::infinity();
      long double reference = std::numeric_limits<long double>::infinity();
      for (int k = 0; k < segments; ++k) {
        brute = std::min(brute, std::sqrt(squared_distance_to_segment(p, a[k], b[k])));
        reference = std::min(reference, reference_distance(p, a[k], b[k]));
      }
      REQUIRE(tree(p) == brute);  // the same formula on the same segments: no tree may prune the nearest
      // Started from any segment (the previous query's nearest, or one at random), the same distance.
      int hint = q % 2 == 0 ? static_cast<int>(random() % segments) : previous_nearest;
      REQUIRE(tree(p, hint) == brute);
      previous_nearest = hint;
      // Capped: the minimum with the cap, whatever the cap.
      for (double cap : {0.0, 0.5 * brute, brute, 2.0 * brute + 1e-3}) {
        int start = -1;
        REQUIRE(tree.within(p, cap, start) == std::min(brute, cap));
      }
      // The formula's rounding: a few ulps of the coordinates' magnitude (1.2), relative to the squared distance.
      CHECK(std::abs(static_cast<long double>(tree(p)) - reference) <= 1e-15L + 1e-12L * reference);
    }
  }
}

TEST_CASE("degenerate segments are skipped and an empty set is infinitely far", "[distance]") {
  const SegmentDistance none({{0.5, 0.5}}, {{0.5, 0.5}});
  CHECK(none.empty());
  CHECK(std::isinf(none({0.0, 0.0})));
  const SegmentDistance one({{0.5, 0.5}, {0.0, 0.0}}, {{0.5, 0.5}, {1.0, 0.0}});
  CHECK_FALSE(one.empty());
  CHECK(one({0.5, 0.25}) == 0.25);
  CHECK(one({-3.0, 4.0}) == 5.0);  // beyond an end: the distance to the end
}

TEST_CASE("a point on a segment is at distance zero and exact on axis-aligned pieces", "[distance]") {
  // Pixel-crack rings are axis-aligned: the distance there is exact.
  const SegmentDistance cracks({{0.0, 0.0}, {1.0, 0.0}}, {{1.0, 0.0}, {1.0, 1.0}});
  CHECK(cracks({0.25, 0.0}) == 0.0);
  CHECK(cracks({0.25, 0.125}) == 0.125);
  CHECK(cracks({1.5, 0.5}) == 0.5);
}

TEST_CASE("queries along a curve, each started from the last answer, read the grid and give the exact minimum", "[distance]") {
  // A closed wiggly curve of 2 000 short segments, a few long oblique ones across it, and points walked along
  // and across it in order (as the mesh's vertices are asked), so that most searches start within a cell or two.
  std::vector<Vec2> a, b;
  const int pieces = 2000;
  auto curve = [](double t) {
    const double r = 0.3 + 0.02 * std::sin(37.0 * t);
    return Vec2{0.5 + r * std::cos(t), 0.5 + r * std::sin(t)};
  };
  for (int k = 0; k < pieces; ++k) {
    a.push_back(curve(2.0 * M_PI * k / pieces));
    b.push_back(curve(2.0 * M_PI * (k + 1) / pieces));
  }
  a.push_back({0.0, 0.05}), b.push_back({1.0, 0.93});  // long and oblique: listed in the cells it crosses only
  a.push_back({0.9, 0.0}), b.push_back({0.1, 1.0});
  a.push_back({0.2, 0.2}), b.push_back({0.2, 0.8});     // vertical
  const SegmentDistance tree(a, b);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> across(-0.03, 0.03);
  int nearest = -1;
  for (int q = 0; q < 20000; ++q) {
    const double t = 2.0 * M_PI * q / 20000.0;
    const Vec2 on = curve(t);
    // Every fourth point exactly on a segment's end or on the long segment: distance 0 must come out as 0.
    const Vec2 p = q % 4 == 0 ? a[q % pieces] : q % 4 == 1 ? Vec2{0.5, 0.05 + 0.88 * 0.5} : on + Vec2{across(random), across(random)};
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < a.size(); ++k) brute = std::min(brute, squared_distance_to_segment(p, a[k], b[k]));
    brute = std::sqrt(brute);
    REQUIRE(tree(p, nearest) == brute);
    int capped = nearest;
    REQUIRE(tree.within(p, 0.5 * brute + 1e-6, capped) == std::min(brute, 0.5 * brute + 1e-6));
  }
}

TEST_CASE("the tree built on several threads is the one built on one: the same nearest segments", "[distance]") {
  // 100 000 segments (the build splits its large subtrees into tasks): many small closed curves.
  std::vector<Vec2> a, b;
  for (int ring = 0; ring < 1000; ++ring) {
    const Vec2 c{0.03 * (ring % 30) + 0.015, 0.03 * (ring / 30) + 0.015};
    const double r = 0.005 + 0.000007 * ring;
    for (int k = 0; k < 100; ++k) {
      const double t0 = 2.0 * M_PI * k / 100, t1 = 2.0 * M_PI * (k + 1) / 100;
      a.push_back(c + Vec2{r * std::cos(t0), r * std::sin(t0)});
      b.push_back(c + Vec2{r * std::cos(t1), r * std::sin(t1)});
    }
  }
  std::mt19937 random(3);
  std::uniform_real_distribution<double> anywhere(0.0, 1.0);
  std::vector<Vec2> queries(5000);
  for (Vec2& q : queries) q = {anywhere(random), anywhere(random)};
  auto answers = [&](int threads) {
    omp_set_num_threads(threads);
    const SegmentDistance tree(a, b);
    std::vector<std::pair<double, int>> out;
    for (const Vec2& q : queries) {
      int nearest = -1;  // numbered in the tree's own order: the same tree gives the same numbers
      const double d = tree(q, nearest);
      out.push_back({d, nearest});
    }
    return out;
  };
  const int threads = omp_get_max_threads();
  const auto one = answers(1);
  // The distances against brute force on a sample.
  for (int k = 0; k < 50; ++k) {
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < a.size(); ++s) brute = std::min(brute, squared_distance_to_segment(queries[k], a[s], b[s]));
    CHECK(one[k].first == std::sqrt(brute));
  }
  CHECK(answers(2) == one);
  CHECK(answers(3) == one);
  omp_set_num_threads(threads);
}

// Two circles r apart in radius: the bound is at least the Hausdorff distance, r, and at most r plus half the
// longest segment and the chords' sag; and it bounds the difference of the two distances at any point.
TEST_CASE("segment distance: the Hausdorff bound of two polygons", "[geometry]") {
  const auto polygon = [](double radius, int n) {
    std::vector<Vec2> a, b;
    for (int k = 0; k < n; ++k) {
      const double t0 = 2.0 * M_PI * k / n, t1 = 2.0 * M_PI * (k + 1) / n;
      a.push_back({0.5 + radius * std::cos(t0), 0.5 + radius * std::sin(t0)});
      b.push_back({0.5 + radius * std::cos(t1), 0.5 + radius * std::sin(t1)});
    }
    return std::make_pair(a, b);
  };
  const auto [a_from, a_to] = polygon(0.3, 400);
  const auto [b_from, b_to] = polygon(0.27, 300);
  const SegmentDistance to_a(a_from, a_to), to_b(b_from, b_to);
  const double bound = hausdorff_bound(to_a, a_from, a_to, to_b, b_from, b_to);
  const double half_chord = 0.3 * std::sin(M_PI / 300.0) + 1e-12, sag = 0.3 * (1.0 - std::cos(M_PI / 300.0));
  CHECK(bound >= 0.03 - 1e-12);
  CHECK(bound <= 0.03 + half_chord + 2.0 * sag);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-0.5, 1.5);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{coordinate(random), coordinate(random)};
    CHECK(std::abs(to_a(p) - to_b(p)) <= bound);
  }
  const SegmentDistance none({{0.5, 0.5}}, {{0.5, 0.5}});
  CHECK(std::isinf(hausdorff_bound(to_a, a_from, a_to, none, {{0.5, 0.5}}, {{0.5, 0.5}})));
  // A long segment against two short pieces at its ends: its middle is 0.4 from them, though its ends lie on them
  // (a bound from the ends alone would say 0).
  const std::vector<Vec2> long_from{{0.0, 0.0}}, long_to{{1.0, 0.0}}, ends_from{{0.0, 0.0}, {0.9, 0.0}},
      ends_to{{0.1, 0.0}, {1.0, 0.0}};
  const double ends = hausdorff_bound(SegmentDistance(long_from, long_to), long_from, long_to,
                                      SegmentDistance(ends_from, ends_to), ends_from, ends_to);
  CHECK(ends >= 0.4);
  CHECK(ends <= 0.5 + 1e-12);
  // The far piece in the second set only: the bound looks both ways.
  const std::vector<Vec2> with_far_from{{0.0, 0.0}, {0.0, 1.0}}, with_far_to{{1.0, 0.0}, {1.0, 1.0}};
  for (const bool swapped : {false, true}) {
    const SegmentDistance near_set(long_from, long_to), far_set(with_far_from, with_far_to);
    const double both = swapped ? hausdorff_bound(far_set, with_far_from, with_far_to, near_set, long_from, long_to)
                                : hausdorff_bound(near_set, long_from, long_to, far_set, with_far_from, with_far_to);
    CHECK(both >= 1.0);
  }
  // A non-finite end claims no bound.
  const std::vector<Vec2> bad_from{{0.0, 0.0}}, bad_to{{std::numeric_limits<double>::quiet_NaN(), 0.0}};
  const double bad = hausdorff_bound(SegmentDistance(long_from, long_to), long_from, long_to,
                                     SegmentDistance(bad_from, bad_to), bad_from, bad_to);
  CHECK_FALSE(bad <= 1e300);
}

