#include "corners/corners.hpp"
#include "model/clear_subcritical.hpp"
#include "model/polish.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace curvesmooth;

namespace {
const double kNoClamp = std::numeric_limits<double>::infinity();  // the plain heat flow
}  // namespace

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
    polish_level_set(mesh, phi, sigma, kNoClamp);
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
    polish_level_set(mesh, phi, sigma, kNoClamp);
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
    polish_level_set(mesh, phi, 0.0, kNoClamp);
    CHECK(phi == before);
  }
}

namespace {

// Least-squares amplitude A of y = y0 + A cos(k x) through the zero set's segment end points.
double cosine_amplitude(const ZeroSegments& zero, double y0, double k) {
  double num = 0.0, den = 0.0;
  for (const std::vector<Vec2>* ends : {&zero.a, &zero.b})
    for (const Vec2& p : *ends) num += (p.y - y0) * std::cos(k * p.x), den += std::cos(k * p.x) * std::cos(k * p.x);
  return num / den;
}

}  // namespace

// n implicit steps of t / n damp the mode cos(k x) of a nearly straight curve by (1 + t k^2 / n)^-n
// (the heat equation's symbol; the Gaussian is the limit exp(-t k^2)). Here t k^2 = 1.
TEST_CASE("polish: n implicit steps damp a wiggle by (1 + t k^2 / n)^-n", "[polish]") {
  const double h = 1.0 / 256.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const double k = 2.0 * M_PI * 4.0;      // wavelength 64 h; cos(k x) meets the Neumann sides at x = 0, 1
  const double amplitude = 0.5 * h;       // slope a k = 0.05: the signed distance is y - f(x) to 0.1 %
  const double y0 = 0.5 + 0.3 * h;
  const double sigma = std::sqrt(2.0) / k;  // t = sigma^2 / 2 = 1 / k^2
  std::vector<double> start(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i)
    start[i] = mesh.point[i].y - y0 - amplitude * std::cos(k * mesh.point[i].x);
  for (const int steps : {1, 2, 4}) {
    std::vector<double> phi = start;
    polish_level_set(mesh, phi, sigma, kNoClamp, {}, kNoClamp, steps);
    const double ratio = cosine_amplitude(zero_segments(mesh, phi), y0, k) / amplitude;
    const double expected = std::pow(1.0 + 1.0 / steps, -steps);  // 0.5, 0.444, 0.410
    INFO(steps << " steps: amplitude ratio " << ratio << ", expected " << expected);
    // P1 on a mesh of 64 h per wavelength: the discrete symbol is k^2 (1 + O(k^2 h^2)), k^2 h^2 = 0.01;
    // the zero set is linear per triangle, chord error ~ a (k h)^2 / 8. Both move the ratio by < 0.001.
    CHECK(ratio == Approx(expected).margin(0.003));
  }
}

// Zero diffusivity near a corner keeps the corner where the plain heat flow rounds it.
TEST_CASE("polish: the sharp-turn guard keeps a square's tips sharp", "[polish][corners]") {
  const double h = 1.0 / 256.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const double half = 0.25 + 0.3 * h, sigma = 8.0 * h;
  std::vector<double> box(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) {  // exact signed distance of the square
    const double qx = std::abs(mesh.point[i].x - 0.5) - half, qy = std::abs(mesh.point[i].y - 0.5) - half;
    box[i] = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
  }
  const std::vector<Vec2> tips{{0.5 + half, 0.5 + half}, {0.5 - half, 0.5 + half}, {0.5 - half, 0.5 - half},
                               {0.5 + half, 0.5 - half}};
  auto tip_gap = [&](const std::vector<double>& phi) {  // largest distance from a tip to the zero set
    const ZeroSegments zero = zero_segments(mesh, phi);
    double worst = 0.0;
    for (const Vec2& tip : tips) {
      double nearest = 1.0;
      for (const Vec2& p : zero.a) nearest = std::min(nearest, distance(p, tip));
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  std::vector<double> plain = box, guarded = box;
  polish_level_set(mesh, plain, sigma, kNoClamp);
  // The guard the default polish uses: sharp turns of the curve itself (here h plays the pixel).
  const std::vector<Vec2> sharp = sharp_turn_points(zero_contour(mesh, box), h, 2.0 / (4.0 * h));
  const std::vector<double> guard = distance_guard(mesh.point, sharp, 2.0 * sigma);
  polish_level_set(mesh, guarded, sigma, kNoClamp, guard);
  INFO("tip to curve: plain " << tip_gap(plain) / h << " h, guarded " << tip_gap(guarded) / h << " h");
  // Unguarded, curvature flow for time t cuts a right-angle tip at a depth ~ sqrt(t) = 5.7 h. Guarded,
  // the tip sits in a region of zero diffusivity (the sharp turns reach several h along each side).
  CHECK(tip_gap(plain) > 3.0 * h);
  CHECK(tip_gap(guarded) < 0.5 * h);
  // Away from the corners the guard does nothing: the middle of a side has the full diffusivity.
  CHECK(distance_guard({{0.5, 0.5 + half}}, sharp, 2.0 * sigma)[0] == 1.0);
}

// Sharp turns over a 10 px window: both ends of a thin bar (180 degrees within one window), none on
// its long sides, and none on a disk of radius 35 px (the chords turn by 2 * 10 / 35 rad = 33 degrees).
TEST_CASE("sharp_turn_points finds the ends of a thin bar and nothing on a round blob", "[polish][corners]") {
  const double pixel = 1.0 / 512, lambda = 2.0 / (4.0 * pixel);
  const Polyline bar{{0.3, 0.5}, {0.3 + 200 * pixel, 0.5}, {0.3 + 200 * pixel, 0.5 + 16 * pixel}, {0.3, 0.5 + 16 * pixel}};
  const std::vector<Vec2> sharp = sharp_turn_points({bar}, pixel, lambda);
  REQUIRE(!sharp.empty());
  bool left = false, right = false;
  for (const Vec2& p : sharp) {
    const double x_px = (p.x - 0.3) / pixel;
    CHECK((x_px < 20.0 || x_px > 180.0));  // within two windows of an end
    left = left || x_px < 20.0, right = right || x_px > 180.0;
  }
  CHECK(left);
  CHECK(right);
  CHECK(sharp_turn_points({synthetic::circle({0.5, 0.5}, 35 * pixel, 400)}, pixel, lambda).empty());
}

// The clamp: the zero set moves by at most max_shift, so a strip thicker than 2 max_shift survives a
// polish that would remove it. Unclamped, heat flow of the strip's distance |x - c| - a lifts its
// minimum to E|sigma Z| - a = 0.80 sigma - a > 0: the strip vanishes.
TEST_CASE("polish: the clamp keeps the zero set within max_shift and thin parts alive", "[polish]") {
  const double h = 1.0 / 256.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const double c = 0.5 + 0.3 * h, a = 3.0 * h, sigma = 8.0 * h, max_shift = 2.0 * h;
  std::vector<double> strip(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) strip[i] = std::abs(mesh.point[i].x - c) - a;
  std::vector<double> plain = strip, clamped = strip;
  polish_level_set(mesh, plain, sigma, kNoClamp);
  polish_level_set(mesh, clamped, sigma, max_shift);
  CHECK(zero_segments(mesh, plain).a.empty());  // 0.80 sigma = 6.4 h > a = 3 h
  const ZeroSegments zero = zero_segments(mesh, clamped);
  REQUIRE(!zero.a.empty());
  double worst = 0.0;
  for (const std::vector<Vec2>* ends : {&zero.a, &zero.b})
    for (const Vec2& p : *ends) worst = std::max(worst, std::abs(std::abs(p.x - c) - a));
  INFO("largest move of the strip's sides: " << worst / h << " h");
  CHECK(worst <= max_shift + 1e-9);
  CHECK(worst > 0.5 * max_shift);  // the clamp binds: the flow did try to move the sides
}

// A vertex with phi exactly 0 inside the set bounds a ring of zero area: the polish must read it as on
// the curve (signed distance 0), not as outside at the far distance, which planted a hole there.
TEST_CASE("polish: an isolated zero vertex inside the set does not become a hole", "[polish]") {
  const double h = 1.0 / 128.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const Vec2 c{0.5, 0.5};
  std::vector<double> phi(mesh.vertex_count());
  int zero_vertex = -1;
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    phi[i] = distance(mesh.point[i], c) - 0.3;
    if (zero_vertex < 0 && distance(mesh.point[i], {0.45, 0.5}) < 0.75 * h) zero_vertex = i;
  }
  REQUIRE(zero_vertex >= 0);
  phi[zero_vertex] = 0.0;
  REQUIRE(zero_contour(mesh, phi).size() == 1);  // the zero vertex makes no ring of its own
  polish_level_set(mesh, phi, 4.0 * h, 2.0 * h);
  CHECK(zero_contour(mesh, phi).size() == 1);
  CHECK(phi[zero_vertex] < 0.0);
}

// Sub-critical rings are cleared from phi before the polish: a disk below the critical radius goes,
// one above stays, and a hole inside a cleared disk goes with it.
TEST_CASE("clear_subcritical_regions removes the rings below the critical disk from phi", "[polish][subcritical]") {
  const double h = 1.0 / 256.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const double critical = 0.05;
  std::vector<double> phi(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const Vec2 p = mesh.point[i];
    const double big = distance(p, {0.3, 0.5}) - 0.1;                // radius 2 r_c: kept
    const double small = distance(p, {0.75, 0.5}) - 0.04;            // radius 0.8 r_c: cleared
    const double hole = 0.015 - distance(p, {0.75 + 0.01, 0.5});     // a hole in the small disk
    phi[i] = std::min(big, std::max(small, hole));
  }
  REQUIRE(zero_contour(mesh, phi).size() == 3);
  const int cleared =
      clear_subcritical_regions(mesh, zero_contour(mesh, phi), phi, 1.0, 1.0, [&](const Polyline&) { return critical; });
  CHECK(cleared == 2);
  const std::vector<Polyline> rings = zero_contour(mesh, phi);
  REQUIRE(rings.size() == 1);
  CHECK(rings[0][0].x < 0.5);  // the big disk
}

// Truncating the signed distance first keeps a strip of half-width a ~ sigma from thinning: the heat flow
// of |x - c| - a moves each side inwards (E|a + sigma Z| > a), that of the ramp truncated at +-sigma / 2
// moves them only by what of the far side's ramp reaches across the strip (a Gaussian tail at 1.5 sigma).
TEST_CASE("polish: truncating the distance keeps a thin strip's width", "[polish]") {
  const double h = 1.0 / 256.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const double c = 0.5 + 0.3 * h, sigma = 8.0 * h, a = 1.0 * sigma;
  std::vector<double> strip(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) strip[i] = std::abs(mesh.point[i].x - c) - a;
  auto half_width = [&](const std::vector<double>& phi) {
    const ZeroSegments zero = zero_segments(mesh, phi);
    double sum = 0.0;
    for (const Vec2& p : zero.a) sum += std::abs(p.x - c);
    return zero.a.empty() ? 0.0 : sum / static_cast<double>(zero.a.size());
  };
  std::vector<double> plain = strip, truncated = strip;
  polish_level_set(mesh, plain, sigma, kNoClamp);
  polish_level_set(mesh, truncated, sigma, kNoClamp, {}, 0.5 * sigma);
  const double thinning_plain = a - half_width(plain), thinning_truncated = a - half_width(truncated);
  INFO("thinning of each side: plain " << thinning_plain / h << " h, truncated " << thinning_truncated / h << " h");
  // Continuum (the Gaussian of time t = sigma^2 / 2): the zero moves to the x with E|x + sigma Z| = a,
  // x = 0.71 sigma at a = sigma, a thinning of 0.29 sigma = 2.3 h; 4 implicit steps come close to it.
  // Truncated, what is left is the far side's ramp seen through the scheme's tails: below 0.1 sigma.
  CHECK(thinning_plain == Approx(0.30 * sigma).margin(0.1 * sigma));
  CHECK(std::abs(thinning_truncated) < 0.1 * sigma);
}
