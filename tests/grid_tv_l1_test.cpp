// The pixel-grid TV-L1 yardstick of tools/bench_speed (tools/bench/support/baselines/grid_tv_l1.hpp): its gap
// is a true bound on the distance to the minimum, and it keeps and removes disks as TV-L1 must.
#include "baselines/grid_tv_l1.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

using namespace curvesmooth;

namespace {

// Pixel (c, r) is foreground when its centre is within r of (cx, cy).
cv::Mat disk_mask(int side, double cx, double cy, double radius) {
  cv::Mat mask(side, side, CV_8UC1, cv::Scalar(0));
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column)
      if (std::hypot(column + 0.5 - cx, row + 0.5 - cy) < radius) mask.at<std::uint8_t>(row, column) = 255;
  return mask;
}

// A disk with a ragged edge (each boundary pixel flipped with probability 1/3) and a few specks: a problem
// where the solution differs from the data, small enough to solve to 1e-9.
cv::Mat ragged_mask(int side) {
  cv::Mat mask = disk_mask(side, side / 2.0, side / 2.0, side / 3.0);
  cv::Mat edge;
  cv::morphologyEx(mask, edge, cv::MORPH_GRADIENT, cv::Mat());
  std::mt19937 random(3);
  std::uniform_int_distribution<int> flip(0, 2), where(1, side - 2);
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column)
      if (edge.at<std::uint8_t>(row, column) && flip(random) == 0) mask.at<std::uint8_t>(row, column) ^= 255;
  for (int k = 0; k < 4; ++k) mask.at<std::uint8_t>(where(random), where(random)) = 255;
  return mask;
}

}  // namespace

TEST_CASE("the grid TV-L1 gap is a true bound: P(u) is within gap * P(u) of a reference solved to 1e-9",
          "[baselines][grid_tv_l1][gap]") {
  const double lambda_px = 0.5;  // R = 4 px, the default
  const cv::Mat f = baselines::pixel_signed_distance(ragged_mask(40));
  baselines::GridTvL1Settings tight;
  tight.gap_tol = 1e-9;
  tight.max_steps = 2000000;
  const baselines::GridTvL1Result reference = baselines::solve_grid_tv_l1(f, lambda_px, tight);
  REQUIRE(reference.converged);
  REQUIRE(reference.gap >= 0.0);
  const double reference_energy = baselines::grid_tv_l1_energy(reference.u, f, lambda_px);
  CHECK(reference_energy == Approx(reference.primal).epsilon(1e-12));

  for (const double tol : {1e-2, 1e-3, 1e-5}) {
    CAPTURE(tol);
    baselines::GridTvL1Settings settings;
    settings.gap_tol = tol;
    const baselines::GridTvL1Result r = baselines::solve_grid_tv_l1(f, lambda_px, settings);
    REQUIRE(r.converged);
    CHECK(r.gap >= 0.0);
    CHECK(r.gap <= tol);
    const double energy = baselines::grid_tv_l1_energy(r.u, f, lambda_px);
    CAPTURE(energy, reference_energy, r.gap);
    CHECK(energy == Approx(r.primal).epsilon(1e-12));
    // P(u) - min P <= gap P(u), and min P lies within 1e-9 P_ref below P_ref.
    CHECK(energy - reference_energy <= r.gap * energy + 1e-9 * reference_energy);
    CHECK(energy >= reference_energy * (1.0 - 1e-9));
  }
}

TEST_CASE("grid TV-L1 keeps a disk of twice the critical radius 2 / lambda and removes one of half of it",
          "[baselines][grid_tv_l1][analytic]") {
  const double lambda_px = 0.25;            // critical radius 2 / lambda = 8 px
  const double critical = 2.0 / lambda_px;
  SECTION("r = 2 (2 / lambda): kept, the same disk within a pixel along its edge") {
    const cv::Mat mask = disk_mask(64, 32, 32, 2.0 * critical);
    const baselines::GridTvL1Result r = baselines::grid_tv_l1(mask, lambda_px);
    CHECK(r.converged);
    cv::Mat changed;
    cv::bitwise_xor(r.mask, mask, changed);
    const double perimeter = 2 * M_PI * 2.0 * critical;
    CAPTURE(cv::countNonZero(changed), cv::countNonZero(mask));
    CHECK(cv::countNonZero(changed) < 0.25 * perimeter);
  }
  SECTION("r = (2 / lambda) / 2: removed") {
    const cv::Mat mask = disk_mask(64, 32, 32, 0.5 * critical);
    const baselines::GridTvL1Result r = baselines::grid_tv_l1(mask, lambda_px);
    CHECK(r.converged);
    CHECK(cv::countNonZero(r.mask) == 0);
  }
}

TEST_CASE("grid TV-L1 returns all-background and all-foreground masks unchanged", "[baselines][grid_tv_l1][edge]") {
  const cv::Mat empty(16, 16, CV_8UC1, cv::Scalar(0)), full(16, 16, CV_8UC1, cv::Scalar(255));
  CHECK(cv::countNonZero(baselines::grid_tv_l1(empty, 0.5).mask) == 0);
  CHECK(cv::countNonZero(baselines::grid_tv_l1(full, 0.5).mask) == 256);
}
