#include "geometry/rings.hpp"
#include "model/curve_flow.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <omp.h>

using namespace curvesmooth;

// Units are pixels here: the flow has no scale of its own.
namespace {

const double kPi = 3.14159265358979323846;
// Every point at full speed.
std::vector<double> free_weights(const Polyline& ring) { return std::vector<double>(ring.size(), 1.0); }

Polyline wiggly_circle(Vec2 c, double r, double amplitude, int mode, int points) {
  Polyline ring;
  for (int i = 0; i < points; ++i) {
    const double theta = 2.0 * kPi * i / points;
    const double rho = r + amplitude * std::cos(mode * theta);
    ring.push_back({c.x + rho * std::cos(theta), c.y + rho * std::sin(theta)});
  }
  return ring;
}

// The cos(mode theta) coefficient of the ring's radius about c, by the angle of each point (trapezoid in theta).
double mode_amplitude(const Polyline& ring, Vec2 c, int mode) {
  double sum = 0.0, total = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 p = ring[i] - c, q = ring[(i + 1) % ring.size()] - c;
    double dtheta = std::atan2(q.y, q.x) - std::atan2(p.y, p.x);
    if (dtheta < -kPi) dtheta += 2.0 * kPi;
    if (dtheta > kPi) dtheta -= 2.0 * kPi;
    const double theta = std::atan2(p.y, p.x) + 0.5 * dtheta;
    sum += 0.5 * (norm(p) + norm(q)) * std::cos(mode * theta) * dtheta;
    total += dtheta;
  }
  return 2.0 * sum / total;
}

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool is_simple(const Polyline& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_cross(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n])) return false;
    }
  return true;
}

}  // namespace

// Linearized about a circle of radius r, curve-shortening flow damps the radius's cos(k theta) mode at the
// rate (k^2 - 1) / r^2; the circle itself shrinks as r^2 = r0^2 - 2 t (the area is given back only at the end),
// so the amplitude falls by exp(-(k^2 - 1) / 2 ln(r0^2 / (r0^2 - 2 t))).
TEST_CASE("curve flow: a wiggle on a circle decays at the rate (k^2 - 1) / r^2 and the area is kept", "[curve_flow]") {
  const Vec2 c{500.0, 500.0};
  const double r0 = 100.0, amplitude = 1.0;
  const int k = 8;
  const double t = r0 * r0 / (k * k - 1);  // one e-fold
  const Polyline ring = wiggly_circle(c, r0, amplitude, k, 2000);
  const std::vector<Polyline> flowed = curve_shortening_flow({ring}, free_weights(ring), t, 200, 1000.0, 1000.0, 1e-9, 0.01);
  REQUIRE(flowed.size() == 1);
  const double predicted =
      amplitude * std::exp(-0.5 * (k * k - 1) * std::log(r0 * r0 / (r0 * r0 - 2.0 * t)));
  const double measured = mode_amplitude(flowed[0], c, k);
  INFO("amplitude " << measured << ", predicted " << predicted);
  // Implicit Euler in 200 steps: (1 + x / N)^-N = e^-x (1 + x^2 / 2N), 0.3 %; the linearization (a k / r)^2, 0.6 %.
  CHECK(std::abs(measured / predicted - 1.0) < 0.02);
  CHECK(std::abs(twice_signed_area(flowed[0]) / twice_signed_area(ring) - 1.0) < 1e-12);
}

// Gauss-Bonnet: under curve-shortening flow a simple closed curve loses area at 2 pi exactly, whatever its shape;
// straight sides do not move, so giving the area back moves them out by 2 pi t / L. A strip thinner than the
// flow's reach sqrt(2 t) therefore keeps its width, where a heat flow of its signed distance would thin it.
TEST_CASE("curve flow: a thin strip keeps its width and its sides move out by 2 pi t / L", "[curve_flow]") {
  // A stadium: straight sides 200 px long, 1.5 px apart, with round caps of 40 points each.
  const double width = 1.5, length = 200.0, t = 4.5;  // sigma 3 px
  const double cap = 0.5 * width;
  Polyline strip;
  const int per_side = 400, per_cap = 40;
  for (int i = 0; i < per_side; ++i) strip.push_back({100.0 + length * i / per_side, 100.0});
  for (int i = 0; i < per_cap; ++i) {
    const double theta = -0.5 * kPi + kPi * i / per_cap;
    strip.push_back({100.0 + length + cap * std::cos(theta), 100.0 + cap + cap * std::sin(theta)});
  }
  for (int i = 0; i < per_side; ++i) strip.push_back({100.0 + length - length * i / per_side, 100.0 + width});
  for (int i = 0; i < per_cap; ++i) {
    const double theta = 0.5 * kPi + kPi * i / per_cap;
    strip.push_back({100.0 + cap * std::cos(theta), 100.0 + cap + cap * std::sin(theta)});
  }
  const double perimeter = 2.0 * length + 2.0 * kPi * cap;
  const double shift = 2.0 * kPi * t / perimeter;  // 0.07 px
  auto mid_width = [](const Polyline& ring) {
    double low = 1e9, high = -1e9;
    for (const Vec2& p : ring)
      if (std::abs(p.x - 200.0) < 20.0) low = std::min(low, p.y), high = std::max(high, p.y);
    return high - low;
  };
  SECTION("converged in time: the shift is Gauss-Bonnet's") {
    // 400 steps of t / 400 resolve the caps' retreat (speed pi / width, time scale width^2 / pi^2 = 0.23 px^2).
    const std::vector<Polyline> flowed = curve_shortening_flow({strip}, free_weights(strip), t, 400, 1000.0, 1000.0, 1e-9, 0.01);
    REQUIRE(flowed.size() == 1);
    CHECK(is_simple(flowed[0]));
    INFO("width " << mid_width(flowed[0]) << ", expected " << width + 2.0 * shift);
    CHECK(std::abs(mid_width(flowed[0]) - (width + 2.0 * shift)) < 0.05 * 2.0 * shift);
  }
  SECTION("in the product's 16 steps: the strip never thins") {
    const std::vector<Polyline> flowed = curve_shortening_flow({strip}, free_weights(strip), t, 16, 1000.0, 1000.0, 1e-9, 0.01);
    REQUIRE(flowed.size() == 1);
    CHECK(is_simple(flowed[0]));
    CHECK(mid_width(flowed[0]) >= width);
  }
}

TEST_CASE("curve flow: a neck narrower than the flow's reach does not pinch, and points on the image's sides stay",
          "[curve_flow]") {
  // Two disks of radius 20 px joined by a neck 1 px wide and 12 px long, the left disk cut by the image's side x = 0.
  Polyline ring;
  const Vec2 left{15.0, 50.0}, right{67.0, 50.0};
  const double r = 20.0, half = 0.5;
  const double open = std::asin(half / r);
  for (int i = 0; i <= 200; ++i) {  // the right disk, from the neck's lower side round to its upper side
    const double theta = kPi + open + (2.0 * kPi - 2.0 * open) * i / 200;
    ring.push_back({right.x + r * std::cos(theta), right.y - r * std::sin(theta)});
  }
  for (int i = 1; i < 24; ++i) ring.push_back({right.x - r * std::cos(open) - (right.x - left.x - 2.0 * r * std::cos(open)) * i / 24, 50.0 - half});
  for (int i = 0; i <= 200; ++i) {  // the left disk, clipped to x >= 0
    const double theta = open + (2.0 * kPi - 2.0 * open) * i / 200;
    Vec2 p{left.x + r * std::cos(theta), left.y - r * std::sin(theta)};
    p.x = std::max(p.x, 0.0);
    ring.push_back(p);
  }
  for (int i = 1; i < 24; ++i) ring.push_back({left.x + r * std::cos(open) + (right.x - left.x - 2.0 * r * std::cos(open)) * i / 24, 50.0 + half});
  REQUIRE(is_simple(ring));
  const std::vector<Polyline> flowed = curve_shortening_flow({ring}, free_weights(ring), 4.5, 16, 1000.0, 1000.0, 1e-9, 0.01);
  REQUIRE(flowed.size() == 1);
  CHECK(is_simple(flowed[0]));
  // The neck: the narrowest vertical extent at its middle is still about 1 px (its sides are straight).
  double low = 1e9, high = -1e9;
  for (const Vec2& p : flowed[0])
    if (std::abs(p.x - 41.0) < 2.0) low = std::min(low, p.y), high = std::max(high, p.y);
  CHECK(high - low > 0.9);
  int on_side = 0;
  for (const Vec2& p : ring) on_side += p.x == 0.0;
  int kept = 0;
  for (const Vec2& p : flowed[0]) kept += p.x == 0.0;
  CHECK(on_side > 0);
  CHECK(kept == on_side);
}

TEST_CASE("curve flow: each ring flows on its own, whatever the other rings and the number of threads", "[curve_flow]") {
  // 300 wiggly rings of different sizes and point counts, a few of them too small to flow (under 3 points).
  std::vector<Polyline> rings;
  for (int k = 0; k < 300; ++k) {
    const Vec2 c{20.0 + 30.0 * (k % 30), 20.0 + 30.0 * (k / 30)};
    rings.push_back(k % 50 == 7 ? Polyline{c, c + Vec2{1.0, 0.0}} : wiggly_circle(c, 4.0 + k % 9, 0.5, 3 + k % 5, 40 + 7 * (k % 13)));
  }
  std::vector<double> weight;
  for (const Polyline& ring : rings) weight.insert(weight.end(), ring.size(), 1.0);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<Polyline> one = curve_shortening_flow(rings, weight, 2.0, 20, 1000.0, 1000.0, 1e-9, 0.05, 0.5);
  REQUIRE(one.size() == rings.size());
  auto same_bits = [](const Polyline& p, const Polyline& q) {
    if (p.size() != q.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p[i].x != q[i].x || p[i].y != q[i].y) return false;
    return true;
  };
  for (int k : {0, 7, 123, 299}) {  // alone
    const std::vector<Polyline> alone =
        curve_shortening_flow({rings[k]}, std::vector<double>(rings[k].size(), 1.0), 2.0, 20, 1000.0, 1000.0, 1e-9, 0.05, 0.5);
    CHECK(same_bits(alone[0], one[k]));
  }
  for (int n : {2, 3}) {
    omp_set_num_threads(n);
    const std::vector<Polyline> many = curve_shortening_flow(rings, weight, 2.0, 20, 1000.0, 1000.0, 1e-9, 0.05, 0.5);
    REQUIRE(many.size() == one.size());
    for (std::size_t k = 0; k < one.size(); ++k) CHECK(same_bits(one[k], many[k]));
  }
  omp_set_num_threads(threads);
}
