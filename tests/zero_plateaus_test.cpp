#include "level_set/energy.hpp"
#include "level_set/zero_plateaus.hpp"
#include "mesh/triangulation.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

constexpr double slope = 0.01;  // FlowSettings::plateau_slope

// The unit square's mesh with psi0 the signed distance to a circle of radius rho at the centre (negative inside, or
// outside for a hole) and phi = psi0 outside the disk but flat at 0 inside it (+-1e-12 in a pattern, and exact zeros),
// as a solve leaves a near-critical blob whose flat top the fidelity pinned at 0.
struct FlatDisk {
  FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.005);
  std::vector<double> psi0, phi;
};

FlatDisk flat_disk(double rho, bool hole = false) {
  FlatDisk d;
  for (int i = 0; i < d.mesh.vertex_count(); ++i) {
    const double signed_distance = distance(d.mesh.point[i], Vec2{0.5, 0.5}) - rho;
    d.psi0.push_back(hole ? -signed_distance : signed_distance);
    d.phi.push_back(signed_distance >= 0.0 ? d.psi0.back() : i % 3 == 0 ? 1e-12 : i % 3 == 1 ? -1e-12 : 0.0);
  }
  return d;
}

// Whether every vertex of the disk (two triangles in from its rim) is on the given side with its |phi| kept (1e-12
// for a 0), and every vertex outside the disk unchanged.
bool decided(const FlatDisk& before, const std::vector<double>& phi, double rho, double side) {
  for (int i = 0; i < before.mesh.vertex_count(); ++i) {
    const double r = distance(before.mesh.point[i], Vec2{0.5, 0.5});
    if (r < rho - 0.01 && phi[i] != side * std::max(std::abs(before.phi[i]), 1e-12)) return false;
    if (r > rho + 0.01 && phi[i] != before.phi[i]) return false;
  }
  return true;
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

TEST_CASE("a triangle's curve energies add up to curve_energy", "[zero_plateaus][identity]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 0.8, 0.05);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-0.1, 0.1);
  std::vector<double> phi, psi0, lambda;
  for (int i = 0; i < mesh.vertex_count(); ++i)
    phi.push_back(value(random)), psi0.push_back(value(random)), lambda.push_back(10.0 + 100.0 * std::abs(value(random)));
  Energy sum;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const Energy share = triangle_curve_energy(mesh, t, {phi[v[0]], phi[v[1]], phi[v[2]]}, psi0, lambda);
    sum.length += share.length, sum.fidelity += share.fidelity;
  }
  const Energy whole = curve_energy(mesh, phi, psi0, lambda);
  // The same terms summed in another grouping: equal to the sums' rounding.
  CHECK(sum.length == Approx(whole.length).epsilon(1e-12));
  CHECK(sum.fidelity == Approx(whole.fidelity).epsilon(1e-12));
  CHECK(whole.length > 1.0);
}

TEST_CASE("a phi with no plateau at zero is left as it is", "[zero_plateaus]") {
  const FlatDisk d = flat_disk(0.2);
  std::vector<double> phi = d.psi0;  // a signed distance: |grad phi| = 1 everywhere
  const std::vector<double> lambda(phi.size(), 10.0);
  CHECK(decide_zero_plateaus(d.mesh, phi, d.psi0, lambda, slope) == 0);
  CHECK(phi == d.psi0);
}

TEST_CASE("a plateau at 0 goes whole to the side the disk's curve energy chooses", "[zero_plateaus]") {
  // Keeping a disk of radius rho that is the data costs its perimeter 2 pi rho; removing it costs lambda pi rho^2:
  // kept when lambda > 2 / rho (SPEC.md section 2). A hole is the same with the sides swapped. 20 % off the critical
  // lambda the two differ by a fifth of 2 pi rho, far above the O(h) the mesh's rim puts on either.
  const double rho = 0.2, critical = 2.0 / rho;
  for (const bool hole : {false, true})
    for (const double share : {0.8, 1.25}) {
      CAPTURE(hole, share);
      const FlatDisk d = flat_disk(rho, hole);
      std::vector<double> phi = d.phi;
      const std::vector<double> lambda(phi.size(), share * critical);
      CHECK(decide_zero_plateaus(d.mesh, phi, d.psi0, lambda, slope) == 1);
      const bool kept = share > 1.0;  // the data's side: inside for a disk, outside for a hole
      CHECK(decided(d, phi, rho, kept != hole ? -1.0 : 1.0));
      // The choice is the lower curve energy of the two.
      std::vector<double> other = phi;
      for (std::size_t i = 0; i < other.size(); ++i)
        if (distance(d.mesh.point[i], Vec2{0.5, 0.5}) < rho - 0.01) other[i] = -other[i];
      CHECK(curve_energy(d.mesh, phi, d.psi0, lambda).total() < curve_energy(d.mesh, other, d.psi0, lambda).total());
    }
}

TEST_CASE("near-critical nuclei at R 16 px: the loop stops by its own rule, not at the cycle cap", "[zero_plateaus][loop]") {
  // 128 x 128 px of samples/bbbc039_crop.png tiled (the bench's nucleus tile, top-left corner at (160, 40)): two
  // nuclei sit at the critical radius, their flat tops pinned at 0. Before their plateaus were decided whole, the
  // sign pattern the gap left there changed with every solve, SIZING refined around it and the loop ran its 10 cycles.
  const cv::Mat crop = cv::imread(std::string(CURVESMOOTH_SAMPLES_DIR) + "/bbbc039_crop.png", cv::IMREAD_GRAYSCALE);
  REQUIRE(crop.cols == 232);
  cv::Mat tile;
  cv::repeat(crop, 2, 2, tile);
  Options options;
  options.radius_px = 16.0;
  const Result result = smooth(tile(cv::Rect(160, 40, 128, 128)).clone(), options);
  CHECK(result.report.stop != StopReason::MaxCycles);
  CHECK(result.report.cycles.size() <= 3);  // measured: 2
  for (const CycleStats& cycle : result.report.cycles) CHECK(cycle.steady);
  CHECK(result.report.cycles.front().zero_plateaus > 0);  // the report says where the decision happened
}
