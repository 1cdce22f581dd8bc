#include "level_set/polish.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace curvesmooth;

// Issue 8 polish: one implicit heat step (M + t K) phi = M d of the signed distance d, t = sigma^2 / 2.
// To first order the zero level set moves by curvature * t (curve-shortening flow for time t), so a
// disk of radius r well above sigma shrinks by t / r and a straight edge does not move.
TEST_CASE("polish: a disk shrinks by t / r and a straight edge stays", "[polish]") {
  const double h = 1.0 / 256.0;  // mesh size (one "pixel")
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const double sigma = 12.0 * h;
  const double t = 0.5 * sigma * sigma;

  SECTION("disk") {
    const Vec2 c{0.5, 0.5};
    const double r = 0.25;
    std::vector<double> phi(mesh.vertex_count());
    for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] = distance(mesh.point[i], c) - r;
    polish_level_set(mesh, phi, sigma);
    const ZeroSegments zero = zero_segments(mesh, phi);
    REQUIRE(!zero.a.empty());
    double sum = 0.0, lo = 1.0, hi = 0.0;
    for (std::size_t k = 0; k < zero.a.size(); ++k) {
      const double rho = distance(zero.a[k], c);
      sum += rho, lo = std::min(lo, rho), hi = std::max(hi, rho);
    }
    const double mean = sum / static_cast<double>(zero.a.size());
    const double expected = r - t / r;  // t / r = 1.1 mesh sizes here
    INFO("mean radius " << mean << ", expected " << expected << ", shift " << (r - mean) / h << " h");
    CHECK(std::abs(mean - expected) < 0.1 * h);  // second-order terms t^2 / r^3 ~ 0.03 h
    CHECK(hi - lo < 0.1 * h);                    // still round
  }

  SECTION("half-plane") {
    const double x0 = 0.4 + 0.3 * h;  // off the mesh's rows and off-centre
    std::vector<double> phi(mesh.vertex_count());
    for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] = mesh.point[i].x - x0;
    polish_level_set(mesh, phi, sigma);
    const ZeroSegments zero = zero_segments(mesh, phi);
    REQUIRE(!zero.a.empty());
    double worst = 0.0;
    for (std::size_t k = 0; k < zero.a.size(); ++k)
      worst = std::max({worst, std::abs(zero.a[k].x - x0), std::abs(zero.b[k].x - x0)});
    INFO("largest offset " << worst / h << " h");
    CHECK(worst < 0.01 * h);
  }

  SECTION("off") {
    std::vector<double> phi(mesh.vertex_count(), 1.0);
    phi[0] = -1.0;
    const std::vector<double> before = phi;
    polish_level_set(mesh, phi, 0.0);
    CHECK(phi == before);
  }
}
