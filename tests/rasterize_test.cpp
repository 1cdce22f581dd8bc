#include "level_set/signed_distance.hpp"
#include "mesh/triangle_locator.hpp"
#include "mesh/triangulation.hpp"
#include "render/pixel_centres.hpp"
#include "render/rasterize_mesh.hpp"
#include "render/sample_phi.hpp"
#include "solve/first_mesh.hpp"
#include "synthetic/noisy_shapes.hpp"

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

namespace {

// The mask as rasterize_phi made it before it filled rows: every centre of every triangle interpolated, in triangle
// order, the last visit winning; the triangles with only values >= 1e-6 max |phi| skipped (they write zeros).
cv::Mat interpolated_mask(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel) {
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  double largest = 0.0;
  for (const double value : phi) largest = std::max(largest, std::abs(value));
  for_each_pixel_centre(
      mesh, phi, width, height, pixel,
      [&](int r, int c, double value) { mask.at<unsigned char>(r, c) = value < 0.0 ? 255 : 0; },
      [&](int t) {
        const TriangleVertices& v = mesh.triangle[t];
        return phi[v[0]] >= 1e-6 * largest && phi[v[1]] >= 1e-6 * largest && phi[v[2]] >= 1e-6 * largest;
      },
      [](int) { return false; }, [](int, int, int) {});
  return mask;
}

}  // namespace

TEST_CASE("rows filled inside the curves give the very mask that interpolating every centre gives", "[render]") {
  // A lattice whose horizontal sides lie on the pixel centres' rows (dy = 1/2 px), a graded first mesh of a disk and
  // a speck, and the rippled circle's fine uniform mesh; on each, fields with their zero sets in several places, one
  // that is 0 everywhere and one with values of both signs only a hair from 0.
  struct Mesh {
    FlatMesh mesh;
    int width, height;
  };
  std::vector<Mesh> meshes;
  meshes.push_back({uniform_flat_mesh(1.0, 1.0, 0.5774 / 64.0), 64, 64});
  {
    const std::vector<Polyline> rings{synthetic::circle({0.5, 0.5}, 0.25, 400),
                                      synthetic::circle({0.8137, 0.1291}, 0.0015, 8)};
    const SignedDistance psi{rings};
    const GradingRule rule{FinestSize::uniform(1.0 / 512.0), 0.5 * (1.0 - 1e-12), 0.5};
    meshes.push_back({graded_first_mesh(psi, 1.0, 1.0, 1.0 / 32.0, rule, 1e9).mesh, 512, 512});
  }
  meshes.push_back({Case().mesh, 512, 384});
  REQUIRE(meshes[0].mesh.point.size() > 4000);
  long filled = 0, centres = 0;
  for (const Mesh& m : meshes) {
    const double pixel = 1.0 / std::max(m.width, m.height);
    for (const double radius : {0.05, 0.2, 0.31, 0.7}) {
      for (const double scale : {1.0, 1e-9}) {
        std::vector<double> phi;
        for (const Vec2& p : m.mesh.point) {
          const double angle = std::atan2(p.y - 0.41, p.x - 0.47);
          phi.push_back(scale * (std::hypot(p.x - 0.47, p.y - 0.41) - radius - 0.02 * std::sin(5 * angle)));
        }
        const cv::Mat expected = interpolated_mask(m.mesh, phi, m.width, m.height, pixel);
        const cv::Mat mask = rasterize_phi(m.mesh, phi, m.width, m.height, pixel);
        INFO(m.width << " px, radius " << radius << ", scale " << scale);
        REQUIRE(cv::countNonZero(mask != expected) == 0);
        filled += cv::countNonZero(mask), centres += static_cast<long>(mask.total());
      }
    }
    const std::vector<double> zeros(m.mesh.point.size(), 0.0);
    CHECK(cv::countNonZero(rasterize_phi(m.mesh, zeros, m.width, m.height, pixel)) == 0);
  }
  CHECK(filled > centres / 10);  // the fields had insides to fill
}

TEST_CASE("rows are not filled on a mesh with a sliver, where a solid triangle's neighbour could read positive",
          "[render]") {
  // A review's counterexample to filling without the mesh's heights: a sliver U, 1e-7 px thin, beside a solid T,
  // the centre (5.5, 0.5) 5e-8 px outside T and inside U, where U reads a positive value; U comes first.
  const double e = 5e-8;
  const FlatMesh mesh =
      make_flat_mesh(20.0, 20.0, {{5.5 + e, 0.0}, {5.5 + e, 10.0}, {15.0, 5.0}, {5.5 - 1e-7, 0.5}}, {{0, 3, 1}, {0, 2, 1}});
  const std::vector<double> phi = {-2.0, -2.0, -2.0, 100.0};
  const cv::Mat mask = rasterize_phi(mesh, phi, 20, 20, 1.0);
  CHECK(cv::countNonZero(mask != interpolated_mask(mesh, phi, 20, 20, 1.0)) == 0);
  CHECK(mask.at<unsigned char>(0, 5) == 0);
}

TEST_CASE("a filled triangle whose corner stops just short of a centre row leaves that row as interpolating does",
          "[render]") {
  // The row y = 2.5 is within the box's slack of the top corner but crosses no side (the chord is empty: under
  // UBSan its infinite ends once became ints, a fuzz finding, tests/fuzz/corpus/smooth_contours/row_past_a_corner).
  const FlatMesh mesh = make_flat_mesh(10.0, 4.0, {{1.0, 0.1}, {8.0, 0.1}, {4.0, 2.5 - 5e-7}}, {{0, 1, 2}});
  const std::vector<double> phi = {-1.0, -1.0, -1.0};
  const cv::Mat mask = rasterize_phi(mesh, phi, 10, 4, 1.0);
  CHECK(cv::countNonZero(mask != interpolated_mask(mesh, phi, 10, 4, 1.0)) == 0);
  CHECK(cv::countNonZero(mask.row(1)) > 0);  // the rows it crosses are filled
  CHECK(cv::countNonZero(mask.row(2)) == 0);
}
