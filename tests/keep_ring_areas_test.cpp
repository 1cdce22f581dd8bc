#include "geometry/rings.hpp"
#include "model/keep_ring_areas.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/triangulation.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace curvesmooth;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The radius of the disk with the ring's area.
double area_radius(const Polyline& ring) { return std::sqrt(std::abs(0.5 * twice_signed_area(ring)) / kPi); }

std::vector<double> circle_phi(const FlatMesh& mesh, Vec2 centre, double r) {
  std::vector<double> phi;
  for (const Vec2& p : mesh.point) phi.push_back(distance(p, centre) - r);
  return phi;
}

}  // namespace

TEST_CASE("a shrunk circle gets its area back; holes and splits are handled", "[polish][area]") {
  const double h = 1.0 / 128.0;
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, h);
  const Vec2 centre{0.5, 0.5};
  const double r = 0.3, shrink = 0.02;
  // The P1 zero set of a distance cone is a polygon inscribed in its circle, so compare it with the zero
  // set of the same cone at the target radius, not with the true circle.
  const std::vector<Polyline> target = zero_contour(mesh, circle_phi(mesh, centre, r));
  REQUIRE(target.size() == 1);

  SECTION("an outer ring moves out by the area it lost over its length") {
    std::vector<double> phi = circle_phi(mesh, centre, r - shrink);
    CHECK(keep_ring_areas(mesh, phi, target, 1.0, 1.0, 0.1, 0.05) == 1);
    const std::vector<Polyline> after = zero_contour(mesh, phi);
    REQUIRE(after.size() == 1);
    // delta = (pi r^2 - pi (r - s)^2) / (2 pi (r - s)) = s + s^2 / (2 (r - s)): second order in s off.
    CHECK(area_radius(after[0]) == Approx(area_radius(target[0])).margin(shrink * shrink / (r - shrink)));
  }
  SECTION("a hole shrinks back: its boundary moves into the hole") {
    std::vector<double> phi = circle_phi(mesh, centre, r + shrink);  // the hole grew
    for (double& v : phi) v = -v;                                   // inside the disk is background now
    std::vector<double> hole_target = circle_phi(mesh, centre, r);
    for (double& v : hole_target) v = -v;
    const std::vector<Polyline> before = zero_contour(mesh, hole_target);
    REQUIRE(before.size() == 2);  // the border of the image and the hole
    CHECK(keep_ring_areas(mesh, phi, before, 1.0, 1.0, 0.1, 0.05) == 1);  // the border ring has no free length
    std::vector<Polyline> after = zero_contour(mesh, phi);
    REQUIRE(after.size() == 2);
    const Polyline& hole = twice_signed_area(after[0]) < 0 ? after[0] : after[1];
    const Polyline& hole_before = twice_signed_area(before[0]) < 0 ? before[0] : before[1];
    CHECK(area_radius(hole) == Approx(area_radius(hole_before)).margin(shrink * shrink / r));
  }
  SECTION("no move beyond max_offset") {
    std::vector<double> phi = circle_phi(mesh, centre, r - shrink);
    keep_ring_areas(mesh, phi, target, 1.0, 1.0, 0.1, 0.005);
    CHECK(area_radius(zero_contour(mesh, phi)[0]) == Approx(r - shrink + 0.005).margin(0.002));
  }
  SECTION("where the polish was held off the curve stays; the rest makes up the area") {
    std::vector<double> phi = circle_phi(mesh, centre, r - shrink);
    const Vec2 held{centre.x + r - shrink, centre.y};  // on the shrunk circle, at 3 o'clock
    CHECK(keep_ring_areas(mesh, phi, target, 1.0, 1.0, 0.1, 0.05, {held}, 0.1) == 1);
    const std::vector<Polyline> after = zero_contour(mesh, phi);
    REQUIRE(after.size() == 1);
    CHECK(area_radius(after[0]) == Approx(area_radius(target[0])).margin(shrink * shrink / (r - shrink)));
    double nearest = 1.0;  // the curve's distance from the held point
    for (const Vec2& p : after[0]) nearest = std::min(nearest, distance(p, held));
    CHECK(nearest < 0.2 * h);
  }
  SECTION("two rings that merged into one are left where they are") {
    std::vector<double> phi;
    for (const Vec2& p : mesh.point)
      phi.push_back(std::min(distance(p, {0.4, 0.5}), distance(p, {0.6, 0.5})) - 0.11);
    const std::vector<double> unchanged = phi;
    const std::vector<Polyline> two{synthetic::circle({0.4, 0.5}, 0.09, 300), synthetic::circle({0.6, 0.5}, 0.09, 300)};
    REQUIRE(zero_contour(mesh, phi).size() == 1);
    CHECK(keep_ring_areas(mesh, phi, two, 1.0, 1.0, 0.1, 0.05) == 0);
    CHECK(phi == unchanged);
  }
  SECTION("a ring that split in two is left where it is") {
    std::vector<double> phi;
    for (const Vec2& p : mesh.point)
      phi.push_back(std::min(distance(p, {0.35, 0.5}), distance(p, {0.65, 0.5})) - 0.12);
    const std::vector<double> unchanged = phi;
    const std::vector<Polyline> one{synthetic::circle(centre, 0.3, 400)};  // both lie nearest to it
    CHECK(keep_ring_areas(mesh, phi, one, 1.0, 1.0, 0.2, 0.05) == 0);
    CHECK(phi == unchanged);
  }
}

// The paper's model keeps a disk above the critical radius as it is (Chan and Esedoglu); the polish's heat
// flow alone would take t / r = (4^2 / 2) / 30 = 0.27 px off its radius. With the areas kept, the default's
// contour has the paper model's area to within a few hundredths of a pixel (the data blur's own
// sigma^2 / 2r = 0.017 px, and the mesh).
TEST_CASE("the default keeps a clean disk's radius", "[polish][area][model]") {
  cv::Mat mask(128, 128, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {64, 64}, 30, cv::Scalar(255), cv::FILLED);
  Options paper;
  paper.model = Model::Paper;
  const Result tv = smooth(mask, paper), ours = smooth(mask);
  REQUIRE(tv.contours.size() == 1);
  REQUIRE(ours.contours.size() == 1);
  auto radius = [](const Contour& c) {
    Polyline ring;
    for (const Point2& p : c.points) ring.push_back({p.x, p.y});
    return area_radius(ring);
  };
  INFO("paper " << radius(tv.contours[0]) << " px, default " << radius(ours.contours[0]) << " px");
  CHECK(std::abs(radius(ours.contours[0]) - radius(tv.contours[0])) < 0.05);
}
