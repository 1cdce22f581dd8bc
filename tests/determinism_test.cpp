#include "mesh/flat_mesh.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/corner_shapes.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace curvesmooth;

// CGAL's storage order depends on the order of insertions (and, before flatten() sorted it, on the
// process's history). The flat arrays the solvers run on must depend on the triangulation only.
TEST_CASE("flatten gives the same arrays whatever order the points were inserted in", "[determinism][mesh]") {
  std::vector<CgalPoint> points;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  for (CgalPoint corner : {CgalPoint(0, 0), CgalPoint(1, 0), CgalPoint(1, 1), CgalPoint(0, 1)}) points.push_back(corner);
  for (int i = 0; i < 400; ++i) points.push_back(CgalPoint(coordinate(random), coordinate(random)));
  for (int i = 0; i <= 8; ++i)  // co-circular points, as on the initial grid
    for (int j = 0; j <= 8; ++j) points.push_back(CgalPoint(i / 8.0, j / 8.0));
  Delaunay forward;
  for (const CgalPoint& p : points) forward.insert(p);
  std::shuffle(points.begin(), points.end(), random);
  Delaunay shuffled;
  for (const CgalPoint& p : points) shuffled.insert(p);
  const FlatMesh a = flatten(forward, 1.0, 1.0), b = flatten(shuffled, 1.0, 1.0);
  REQUIRE(a.vertex_count() == b.vertex_count());
  REQUIRE(a.triangle.size() == b.triangle.size());
  for (int i = 0; i < a.vertex_count(); ++i) {
    CHECK(a.point[i].x == b.point[i].x);
    CHECK(a.point[i].y == b.point[i].y);
  }
  CHECK(a.triangle == b.triangle);
}

TEST_CASE("smooth() gives bit-identical results when called again in the same process", "[determinism]") {
  const synthetic::CornerShape shape = synthetic::noisy_circle(160, 1.5);
  const Result first = smooth(shape.mask);
  for (int again = 0; again < 2; ++again) {
    const Result next = smooth(shape.mask);
    CHECK(cv::countNonZero(next.mask != first.mask) == 0);
    CHECK(next.report.energy == first.report.energy);
    REQUIRE(next.contours.size() == first.contours.size());
    for (std::size_t k = 0; k < first.contours.size(); ++k) {
      REQUIRE(next.contours[k].points.size() == first.contours[k].points.size());
      bool same = true;
      for (std::size_t i = 0; i < first.contours[k].points.size(); ++i)
        same = same && next.contours[k].points[i].x == first.contours[k].points[i].x &&
               next.contours[k].points[i].y == first.contours[k].points[i].y;
      CHECK(same);
    }
  }
}

// smooth() reads a 0/255 mask in place (front/foreground.hpp) and solves a square mask in one of its two
// orientations: the caller's pixels must survive both (a transpose assigned to the shared matrix once wrote
// into them, and the next call saw another mask).
TEST_CASE("smooth() leaves the caller's mask as it was, in either orientation", "[determinism]") {
  const synthetic::CornerShape shape = synthetic::noisy_circle(160, 1.5);
  const cv::Mat transposed = shape.mask.t();
  for (const cv::Mat& given : {shape.mask, transposed}) {
    const cv::Mat before = given.clone();
    smooth(given);
    CHECK(cv::countNonZero(given != before) == 0);
  }
}
