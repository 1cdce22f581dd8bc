// The finest size per region (docs/SPEC.md section 5, "The finest size"): the rings a thin part's floor raises lambda
// on keep the finer size, the rest of the image the coarser one, on one lattice.
#include "mesh/finest_size.hpp"
#include "solve/raised_rings.hpp"
#include "synthetic/noisy_shapes.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace curvesmooth;

namespace {

const double kPi = std::acos(-1.0);

// A floor of `value` over the pixels [x0, x0 + side) x [y0, y0 + side) of a 256 px image.
PixelMap square_floor(int x0, int y0, int side, double value) {
  PixelMap floor;
  floor.pixel = 1.0 / 256.0;
  floor.image = cv::Size(256, 256);
  floor.origin = cv::Point(x0, y0);
  floor.value = cv::Mat(side, side, CV_32FC1, cv::Scalar(static_cast<float>(value)));
  return floor;
}

}  // namespace

TEST_CASE("raised_rings takes the rings the floor raises lambda on, with their boxes and length", "[adaptive][sizing]") {
  const double lambda = 100.0;
  const std::vector<Polyline> rings{synthetic::circle({0.5, 0.5}, 0.3, 600), synthetic::circle({0.1, 0.1}, 0.02, 200)};
  // The floor covers pixels 20..31 (0.078 to 0.125), around the small circle, 0.08 to 0.12.
  const RaisedRings raised = raised_rings(rings, square_floor(20, 20, 12, 4.0 * lambda), lambda);
  CHECK(!raised.everywhere);
  REQUIRE(raised.box.size() == 1);
  CHECK(raised.box[0].x0 == Approx(0.08).margin(1e-6));
  CHECK(raised.box[0].x1 == Approx(0.12).margin(1e-6));
  CHECK(raised.box[0].y0 == Approx(0.08).margin(1e-6));
  CHECK(raised.box[0].y1 == Approx(0.12).margin(1e-6));
  // A 200-gon inscribed in the circle: 400 sin(pi / 200) r.
  CHECK(raised.length == Approx(400.0 * std::sin(kPi / 200.0) * 0.02).epsilon(1e-12));
  // A floor at or below the base lambda raises nothing.
  CHECK(raised_rings(rings, square_floor(20, 20, 12, lambda), lambda).box.empty());
  CHECK(raised_rings(rings, PixelMap(), lambda).box.empty());
}

TEST_CASE("finest_size_for takes the lattice that meets both bounds with fewer vertices", "[adaptive][sizing]") {
  RaisedRings raised;
  raised.everywhere = false;
  raised.box = {Box{0.2, 0.2, 0.3, 0.3}};
  const double reach = 0.05;
  SECTION("a short raised ring: the coarse bound elsewhere, the next power-of-two fraction under the fine one on it") {
    raised.length = 1.0;
    // (0.75, 0.75): 10 / 0.75 = 13.3 against (0.5, 1): 1 / 0.5 + 9 / 1 = 11.
    const FinestSize finest = finest_size_for(raised, 10.0, 0.75, 1.0, reach, 1.0, 1.0);
    CHECK(finest.fine == 0.5);
    CHECK(finest.coarse == 1.0);
    CHECK(finest.at({0.25, 0.25}) == 0.5);
    CHECK(finest.at({0.2 - 0.99 * reach, 0.3 + 0.99 * reach}) == 0.5);  // the box grown by the reach
    CHECK(finest.at({0.2 - 0.99 * reach, 0.3 + 0.99 * reach}) == 0.5);
    CHECK(finest.at({0.6, 0.6}) == 1.0);
    CHECK(finest.at({0.2 - 2.0 * reach, 0.25}) == 1.0);  // beyond the reach and the grid's one cell
    CHECK(finest.at({-5.0, 7.0}) == 1.0);                 // outside the domain: the nearest cell's
  }
  SECTION("a long raised ring: the fine bound, the same size everywhere (it and the coarse bound are no power of two "
          "apart)") {
    raised.length = 6.0;  // 10 / 0.75 = 13.3 against 6 / 0.5 + 4 = 16
    const FinestSize finest = finest_size_for(raised, 10.0, 0.75, 1.0, reach, 1.0, 1.0);
    CHECK(finest.is_uniform());
    CHECK(finest.at({0.6, 0.6}) == 0.75);
  }
  SECTION("bounds a power of two apart: one lattice, both sizes") {
    raised.length = 6.0;
    const FinestSize finest = finest_size_for(raised, 10.0, 0.5, 2.0, reach, 1.0, 1.0);
    CHECK(finest.fine == 0.5);
    CHECK(finest.coarse == 2.0);
  }
  SECTION("no raised ring: the coarse bound everywhere; raised everywhere: the fine bound") {
    raised.box.clear();
    raised.length = 0.0;
    CHECK(finest_size_for(raised, 10.0, 0.75, 1.0, reach, 1.0, 1.0).at({0.25, 0.25}) == 1.0);
    CHECK(finest_size_for(RaisedRings{}, 10.0, 0.75, 1.0, reach, 1.0, 1.0).at({0.6, 0.6}) == 0.75);
  }
  SECTION("scaled doubles both sizes over the same region") {
    raised.length = 1.0;
    const FinestSize finest = finest_size_for(raised, 10.0, 0.75, 1.0, reach, 1.0, 1.0).scaled(2.0);
    CHECK(finest.at({0.25, 0.25}) == 1.0);
    CHECK(finest.at({0.6, 0.6}) == 2.0);
  }
}
