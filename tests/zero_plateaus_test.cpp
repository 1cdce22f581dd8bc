#include "level_set/zero_plateaus.hpp"
#include "mesh/triangulation.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

constexpr double slope = 0.01;  // AdaptiveSettings::plateau_slope

// The unit square's mesh with phi = the signed distance to a circle of radius rho at the centre, but flat at 0
// inside it (+-1e-12 in a pattern, and exact zeros), as a solve leaves a near-critical blob whose flat top the
// fidelity pinned at 0.
struct FlatDisk {
  FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.005);
  std::vector<double> phi;
};

FlatDisk flat_disk(double rho) {
  FlatDisk d;
  for (int i = 0; i < d.mesh.vertex_count(); ++i) {
    const double signed_distance = distance(d.mesh.point[i], Vec2{0.5, 0.5}) - rho;
    d.phi.push_back(signed_distance >= 0.0 ? signed_distance : i % 3 == 0 ? 1e-12 : i % 3 == 1 ? -1e-12 : 0.0);
  }
  return d;
}

}  // namespace

TEST_CASE("a signed distance has no plateau at zero", "[zero_plateaus]") {
  const FlatDisk d = flat_disk(0.2);
  std::vector<double> phi;
  for (const Vec2& p : d.mesh.point) phi.push_back(distance(p, Vec2{0.5, 0.5}) - 0.2);  // |grad phi| = 1
  CHECK(zero_plateau_vertices(d.mesh, phi, slope).empty());
}

TEST_CASE("a line crossed at 1.5 times the flat bound is a curve, not a plateau", "[zero_plateaus]") {
  // Flat means all three values within slope times the smallest height of 0, so |grad phi| <= 2 slope where phi
  // crosses 0 (a triangle's smallest height is its least width, and its farthest vertex from the line is at least
  // half of that away): a line crossed at 3 slope is never flat, however the triangles lie on it.
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.01);
  for (const double angle : {0.0, 0.3, 1.0}) {
    std::vector<double> phi;
    for (const Vec2& p : mesh.point)
      phi.push_back(3.0 * slope * ((p.x - 0.5) * std::cos(angle) + (p.y - 0.5) * std::sin(angle)));
    CHECK(zero_plateau_vertices(mesh, phi, slope).empty());
  }
}

TEST_CASE("a blob flat at zero is a plateau, vertex for vertex, and its outside is not", "[zero_plateaus]") {
  const double rho = 0.2;
  const FlatDisk d = flat_disk(rho);
  const std::vector<int> plateau = zero_plateau_vertices(d.mesh, d.phi, slope);
  CHECK(std::is_sorted(plateau.begin(), plateau.end()));
  std::vector<char> on(d.phi.size(), 0);
  for (int v : plateau) on[v] = 1;
  // Two triangles in from the rim every vertex is on it; two triangles out none is (there |phi| >= 0.01 is 2
  // sizes, far above the flat bound).
  int inside = 0, missed = 0, outside = 0;
  for (int i = 0; i < d.mesh.vertex_count(); ++i) {
    const double r = distance(d.mesh.point[i], Vec2{0.5, 0.5});
    if (r < rho - 0.01) ++inside, missed += !on[i];
    if (r > rho + 0.01) outside += on[i];
  }
  CHECK(inside > 4000);
  CHECK(missed == 0);
  CHECK(outside == 0);
}

TEST_CASE("near-critical nuclei at R 16 px: the loop stops by its own rule, not at the cycle cap", "[zero_plateaus][loop]") {
  // 128 x 128 px of samples/bbbc039_crop.png tiled (the bench's nucleus tile, top-left corner at (160, 40)): two
  // nuclei sit at the critical radius, their flat tops pinned at 0. Before SIZING read their plateaus on the data's
  // side, every solve refined vertices inside them and the loop ran its 10 cycles.
  const cv::Mat crop = cv::imread(std::string(CURVESMOOTH_SAMPLES_DIR) + "/bbbc039_crop.png", cv::IMREAD_GRAYSCALE);
  REQUIRE(crop.cols == 232);
  cv::Mat tile;
  cv::repeat(crop, 2, 2, tile);
  Options options;
  options.radius_px = 16.0;
  const Result result = smooth(tile(cv::Rect(160, 40, 128, 128)).clone(), options);
  CHECK(result.report.stop != StopReason::MaxCycles);
  CHECK(result.report.cycles.size() <= 3);  // measured: 3
  for (const CycleStats& cycle : result.report.cycles) CHECK(cycle.steady);
}
