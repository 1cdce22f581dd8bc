#include "corners/corners.hpp"
#include "geometry/rings.hpp"
#include "model/clear_subcritical.hpp"
#include "model/curve_flow.hpp"
#include "model/polish.hpp"
#include "geometry/segment_distance.hpp"
#include "level_set/flow.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace curvesmooth;

namespace {

const double kNoClamp = std::numeric_limits<double>::infinity();

std::vector<double> circle_phi(const FlatMesh& mesh, Vec2 centre, double r) {
  std::vector<double> phi;
  for (const Vec2& p : mesh.point) phi.push_back(distance(p, centre) - r);
  return phi;
}

// Largest distance from the zero set's crossings to the circle (centre, r).
double worst_off_circle(const FlatMesh& mesh, const std::vector<double>& phi, Vec2 centre, double r) {
  const ZeroSegments zero = zero_segments(mesh, phi);
  double worst = 0.0;
  for (const Vec2& p : zero.a) worst = std::max(worst, std::abs(distance(p, centre) - r));
  return zero.a.empty() ? kNoClamp : worst;
}

}  // namespace

// Linear interpolation of a signed distance of curvature at most 1 / r along edges up to sqrt(2) h long errs
// by at most (sqrt(2) h)^2 / (8 r) = h^2 / (4 r) (half the second derivative times the edge's half-length squared).
TEST_CASE("polish: phi from the flowed rings puts the zero set on them within the P1 error", "[polish]") {
  const double h = 1.0 / 256.0, r = 0.25;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const Vec2 c{0.5 + 0.3 * h, 0.5};
  std::vector<double> phi(mesh.vertex_count(), 1.0);  // no zero set of its own: the clamp does not bind
  for (int i = 0; i < mesh.vertex_count(); ++i) phi[i] = 1.0 + distance(mesh.point[i], c);
  const Polyline circle = synthetic::circle(c, r, 4000);  // chord error r (1 - cos(pi / 4000)) = 8e-8
  phi_from_rings(mesh, phi, {circle}, kNoClamp, 1.0, 1.0, 1e-12);
  const double worst = worst_off_circle(mesh, phi, c, r);
  INFO("worst " << worst / h << " h");
  CHECK(worst <= h * h / (4.0 * r) + 1e-7);
  // Inside is negative, and phi is a distance: at the centre it is -r.
  double at_centre = 0.0, nearest = 1.0;
  for (int i = 0; i < mesh.vertex_count(); ++i)
    if (distance(mesh.point[i], c) < nearest) nearest = distance(mesh.point[i], c), at_centre = phi[i];
  CHECK(std::abs(at_centre - (-(r - nearest))) < 1e-6);
}

TEST_CASE("polish: the zero set ends at most max_shift from the solve's", "[polish]") {
  const double h = 1.0 / 256.0, r = 0.25, shift = 2.0 * h;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const Vec2 c{0.5, 0.5 + 0.3 * h};
  std::vector<double> phi = circle_phi(mesh, c, r);
  // Rings 5 h inside the solve's circle, as a tip pulled back too far: the zero set stops 2 h in.
  phi_from_rings(mesh, phi, {synthetic::circle(c, r - 5.0 * h, 4000)}, shift, 1.0, 1.0, 1e-12);
  CHECK(worst_off_circle(mesh, phi, c, r - shift) < 0.05 * h);
}

// With a finite reach only what a raster and a zero contour read is computed: the sign at every vertex and the
// values on every triangle the new zero set crosses, which are then the exact ones, bit for bit. On the coarse mesh
// the crossed triangles' corners lie beyond the first reach, which has to double.
TEST_CASE("polish: a finite reach gives the exact signs everywhere and the exact values where the zero set passes",
          "[polish]") {
  for (const double h : {1.0 / 256.0, 1.0 / 32.0}) {
    const double r = 0.25, shift = 0.25 * h;
    const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
    const Vec2 c{0.5, 0.5 + 0.3 * h};
    const std::vector<double> solved = circle_phi(mesh, c, r);
    const std::vector<Polyline> rings{synthetic::circle(c, r - 0.6 * shift, 4000),
                                      synthetic::circle({0.8, 0.2}, 0.05, 400)};  // a new ring the clamp keeps out
    std::vector<double> exact = solved, near = solved;
    phi_from_rings(mesh, exact, rings, shift, 1.0, 1.0, 1e-12);
    phi_from_rings(mesh, near, rings, shift, 1.0, 1.0, 1e-12, 2.0 * shift);
    int crossed = 0, far = 0;
    for (int i = 0; i < mesh.vertex_count(); ++i) {
      CHECK((exact[i] < 0.0) == (near[i] < 0.0));
      CHECK((exact[i] > 0.0) == (near[i] > 0.0));
      far += exact[i] != near[i];
    }
    for (const TriangleVertices& t : mesh.triangle) {
      const bool negative = exact[t[0]] < 0.0 || exact[t[1]] < 0.0 || exact[t[2]] < 0.0;
      const bool positive = exact[t[0]] > 0.0 || exact[t[1]] > 0.0 || exact[t[2]] > 0.0;
      if (!(negative && positive)) continue;
      ++crossed;
      for (int k = 0; k < 3; ++k) CHECK(near[t[k]] == exact[t[k]]);
    }
    CHECK(crossed > 0);
    CHECK(far > 0);  // the far vertices did take the shortcut
  }
}

// The definition of phi_from_rings' values, computed the long way: the exact distances to the rings and to the old
// zero set over every segment (capped as SegmentDistance::within caps them: the cap where the squared distance is
// not below its square), the winding number at every vertex, the clamp; beyond a reach (which the rings' crossed
// triangles are taken to lie within) the reach with the old sign.
std::vector<double> clamped_by_definition(const FlatMesh& mesh, const std::vector<double>& old_phi,
                                          const std::vector<Polyline>& rings, double max_shift, int& clamped,
                                          double reach = std::numeric_limits<double>::infinity()) {
  const ZeroSegments old = zero_segments(mesh, old_phi);
  std::vector<Vec2> a, b;
  for (const Polyline& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k) a.push_back(ring[k]), b.push_back(ring[(k + 1) % ring.size()]);
  const auto within = [](Vec2 p, const std::vector<Vec2>& from, const std::vector<Vec2>& to, double cap) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < from.size(); ++k)
      if (from[k].x != to[k].x || from[k].y != to[k].y) best = std::min(best, squared_distance_to_segment(p, from[k], to[k]));
    return best < cap * cap ? std::sqrt(best) : cap;
  };
  const EvenOddRule crossings(rings);
  std::vector<double> phi(old_phi.size());
  clamped = 0;
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const Vec2 p = mesh.point[i];
    const double before = within(p, old.a, old.b, reach);
    if (before >= reach) {
      phi[i] = signed_distance_at(old_phi[i], reach);
      continue;
    }
    const double d = within(p, a, b, before + max_shift);
    const double o = signed_distance_at(old_phi[i], before), value = crossings.winding(p) > 0 ? -d : d;
    phi[i] = std::clamp(value, o - max_shift, o + max_shift);
    clamped += phi[i] != value;
  }
  return phi;
}

// Values everywhere (the label path): where a Hausdorff bound of the rings' distance from the old zero set is below
// max_shift, a vertex on the same side of both curves takes the new signed distance with no old distance, one
// between them or with an old phi of exactly 0 its old distance and the clamp. Every value is the definition's, bit
// for bit: with the bound below the shift and the clamp nowhere binding (a wiggly ring), binding wherever the old
// signs are the other way round (the same zero set, so the same bound), binding at old zeros; and with the bound
// above the shift (a dent of 3 h: the old distance everywhere).
TEST_CASE("polish: values everywhere are the clamp's bit for bit with or without the old distance", "[polish]") {
  const double h = 1.0 / 128.0, r = 0.25, shift = 1.2 * h;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const Vec2 c{0.5 + 0.3 * h, 0.5 - 0.1 * h};
  const std::vector<double> circle = circle_phi(mesh, c, r);
  enum class Old { Circle, Flipped, Zeros };
  struct Case {
    const char* name;
    Old old;
    double dent;
    bool bounded, clamps;
  };
  for (const Case& test : {Case{"wiggle", Old::Circle, 0.0, true, false}, Case{"flipped", Old::Flipped, 0.0, true, true},
                           Case{"zeros", Old::Zeros, 0.0, true, true}, Case{"dent", Old::Circle, 3.0 * h, false, true}}) {
    INFO(test.name);
    std::vector<double> solved = circle;
    int zeros = 0;
    for (int i = 0; i < mesh.vertex_count(); ++i) {
      if (test.old == Old::Flipped) solved[i] = -circle[i];
      if (test.old == Old::Zeros && circle[i] > 4.0 * h && i % 7 == 0) solved[i] = 0.0, ++zeros;
    }
    Polyline ring;
    for (int k = 0; k < 3000; ++k) {
      const double angle = 2.0 * M_PI * k / 3000.0, bump = std::max(0.0, std::cos(angle) - 0.95) / 0.05;
      const double radius = r + 0.4 * h * std::sin(23.0 * angle) - test.dent * bump;
      ring.push_back(c + Vec2{radius * std::cos(angle), radius * std::sin(angle)});
    }
    const ZeroSegments old = zero_segments(mesh, solved);
    std::vector<Vec2> a, b;
    for (std::size_t k = 0; k < ring.size(); ++k) a.push_back(ring[k]), b.push_back(ring[(k + 1) % ring.size()]);
    const double bound = hausdorff_bound(SegmentDistance(a, b), a, b, SegmentDistance(old.a, old.b), old.a, old.b);
    REQUIRE((bound < (1.0 - 1e-6) * shift) == test.bounded);
    std::vector<double> phi = solved;
    phi_from_rings(mesh, phi, {ring}, shift, 1.0, 1.0, 1e-12);
    int clamped = 0;
    const std::vector<double> expected = clamped_by_definition(mesh, solved, {ring}, shift, clamped);
    int differ = 0, between = 0;
    for (int i = 0; i < mesh.vertex_count(); ++i) {
      differ += phi[i] != expected[i];
      between += (phi[i] < 0.0) != (solved[i] < 0.0);
    }
    INFO(between << " vertices between the curves, " << clamped << " clamped, " << zeros << " old zeros");
    CHECK(differ == 0);
    CHECK(between > 0);
    CHECK((clamped > 0) == test.clamps);
    if (test.old != Old::Circle) continue;
    // Within a reach (what smooth() asks for; the crossed triangles lie well inside it here): every value is the
    // definition's with the reach, the reach with the old sign beyond it.
    const double reach = shift + 2.0 * h;  // above 2 shift, the least reach phi_from_rings takes
    std::vector<double> near = solved;
    phi_from_rings(mesh, near, {ring}, shift, 1.0, 1.0, 1e-12, reach);
    const std::vector<double> expected_near = clamped_by_definition(mesh, solved, {ring}, shift, clamped, reach);
    int far = 0, crossed = 0;
    for (int i = 0; i < mesh.vertex_count(); ++i) {
      CHECK(near[i] == expected_near[i]);
      far += std::abs(near[i]) == reach;
    }
    for (const TriangleVertices& t : mesh.triangle) {
      if (!((expected[t[0]] < 0.0 || expected[t[1]] < 0.0 || expected[t[2]] < 0.0) &&
            (expected[t[0]] > 0.0 || expected[t[1]] > 0.0 || expected[t[2]] > 0.0)))
        continue;
      ++crossed;
      for (int k = 0; k < 3; ++k) CHECK(near[t[k]] == expected[t[k]]);
    }
    CHECK(crossed > 0);
    CHECK(far > 0);
  }
}

// Two disks the flow pushed into each other are their union (winding number 1 or 2), where the even-odd rule
// would cut a hole at the overlap; a hole (negative ring) inside an outer one is outside.
TEST_CASE("polish: overlapping rings are their union and a hole stays a hole", "[polish]") {
  const double h = 1.0 / 128.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  std::vector<double> phi(mesh.vertex_count(), 1.0);
  std::vector<Polyline> rings{synthetic::circle({0.4, 0.5}, 0.15, 400), synthetic::circle({0.6, 0.5}, 0.15, 400)};
  Polyline hole = synthetic::circle({0.3, 0.5}, 0.04, 100);
  std::reverse(hole.begin(), hole.end());
  rings.push_back(hole);
  REQUIRE(twice_signed_area(rings[0]) > 0.0);
  REQUIRE(twice_signed_area(rings[2]) < 0.0);
  phi_from_rings(mesh, phi, rings, kNoClamp, 1.0, 1.0, 1e-12);
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const Vec2 p = mesh.point[i];
    if (distance(p, {0.5, 0.5}) < 0.05) CHECK(phi[i] < 0.0);  // the overlap
    if (distance(p, {0.3, 0.5}) < 0.02) CHECK(phi[i] > 0.0);  // the hole
  }
}

// A ring closed along the image's sides: those pieces are the image's edge, not a boundary, so a point next to a
// side inside the shape is at its distance from the shape's free boundary.
TEST_CASE("polish: a ring's pieces along the image's sides are no boundary", "[polish]") {
  const double h = 1.0 / 128.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  std::vector<double> phi(mesh.vertex_count(), 1.0);
  const Polyline left_half{{0.0, 0.0}, {0.5, 0.0}, {0.5, 1.0}, {0.0, 1.0}};
  phi_from_rings(mesh, phi, {left_half}, kNoClamp, 1.0, 1.0, 1e-12);
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const Vec2 p = mesh.point[i];
    CHECK(phi[i] == Approx(p.x - 0.5).margin(1e-12));
  }
}

// Zero speed near a corner keeps the corner where the plain flow rounds it.
TEST_CASE("polish: the sharp-turn guard keeps a square's tips sharp", "[polish][corners]") {
  const double h = 1.0 / 256.0;  // plays the pixel
  const double half = 0.25, sigma = 8.0 * h, t = 0.5 * sigma * sigma;
  Polyline square;
  const int per_side = 256;  // every h / 2
  const Vec2 corner[4] = {{0.5 - half, 0.5 - half}, {0.5 + half, 0.5 - half}, {0.5 + half, 0.5 + half}, {0.5 - half, 0.5 + half}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < per_side; ++i) square.push_back(corner[s] + (static_cast<double>(i) / per_side) * (corner[(s + 1) % 4] - corner[s]));
  auto tip_gap = [&](const Polyline& ring) {  // largest distance from a tip to the curve's points
    double worst = 0.0;
    for (const Vec2& tip : corner) {
      double nearest = 1.0;
      for (const Vec2& p : ring) nearest = std::min(nearest, distance(p, tip));
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  const std::vector<double> free(square.size(), 1.0);
  const Polyline plain = curve_shortening_flow({square}, free, t, 16, 1.0, 1.0, 1e-12, 0.01 * h)[0];
  // The guard the default polish uses: sharp turns of the curve itself.
  const std::vector<Vec2> sharp = sharp_turn_points({square}, h, 2.0 / (4.0 * h));
  const std::vector<double> guard = distance_guard(square, sharp, 2.0 * sigma);
  const Polyline guarded = curve_shortening_flow({square}, guard, t, 16, 1.0, 1.0, 1e-12, 0.01 * h)[0];
  INFO("tip to curve: plain " << tip_gap(plain) / h << " h, guarded " << tip_gap(guarded) / h << " h");
  // Unguarded, curvature flow for time t cuts a right-angle tip at a depth ~ sqrt(t) = 5.7 h. Guarded,
  // the tip sits where the speed is zero (the sharp turns reach several h along each side).
  CHECK(tip_gap(plain) > 3.0 * h);
  CHECK(tip_gap(guarded) < 0.5 * h);
  // Away from the corners the guard does nothing: the middle of a side has the full speed.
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
