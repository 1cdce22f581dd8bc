#include "mesh/triangle_locator.hpp"
#include "mesh/triangulation.hpp"
#include "render/rasterize_mesh.hpp"
#include "render/sample_phi.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include <omp.h>

using namespace curvesmooth;

namespace {

// A mesh large enough (over 2^17 triangles) that the pixel pass takes bands of rows on several threads, and a
// field with several curves: the signed distance to a circle less a ripple.
struct Case {
  FlatMesh mesh = uniform_flat_mesh(1.0, 0.75, 0.0025);
  std::vector<double> phi;
  Case() {
    for (const Vec2& p : mesh.point) {
      const double angle = std::atan2(p.y - 0.37, p.x - 0.5);
      phi.push_back(std::hypot(p.x - 0.5, p.y - 0.37) - 0.3 - 0.05 * std::sin(7 * angle));
    }
  }
};

}  // namespace

TEST_CASE("a pixel's sample is the P1 interpolant at its centre, on any number of threads", "[render]") {
  const Case c;
  REQUIRE(c.mesh.triangle_count() > (1 << 17));
  const int width = 512, height = 384;
  const double pixel = 1.0 / width;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const cv::Mat one = sample_phi(c.mesh, c.phi, width, height, pixel);
  const cv::Mat mask_one = rasterize_phi(c.mesh, c.phi, width, height, pixel);
  // Against point location, another path to the same interpolant: equal to the rounding of the barycentric weights.
  const TriangleLocator locator(c.mesh);
  int inside = 0;
  for (int r = 0; r < height; ++r)
    for (int col = 0; col < width; ++col) {
      const double expected = locator.interpolate({(col + 0.5) * pixel, (r + 0.5) * pixel}, c.phi);
      REQUIRE(std::abs(one.at<double>(r, col) - expected) <= 1e-12);
      if (std::abs(expected) > 1e-12) REQUIRE((mask_one.at<unsigned char>(r, col) == 255) == (expected < 0.0));
      inside += mask_one.at<unsigned char>(r, col) == 255;
    }
  CHECK(inside > 0);
  for (int n : {2, 3}) {
    omp_set_num_threads(n);
    const cv::Mat many = sample_phi(c.mesh, c.phi, width, height, pixel);
    const cv::Mat mask_many = rasterize_phi(c.mesh, c.phi, width, height, pixel);
    CHECK(std::memcmp(one.data, many.data, one.total() * one.elemSize()) == 0);  // the same bits
    CHECK(cv::countNonZero(mask_one != mask_many) == 0);
  }
  omp_set_num_threads(threads);
}
