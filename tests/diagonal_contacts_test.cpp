#include "render/diagonal_contacts.hpp"

#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace curvesmooth;

namespace {

cv::Mat phi_grid(std::initializer_list<std::initializer_list<double>> rows) {
  cv::Mat phi(static_cast<int>(rows.size()), static_cast<int>(rows.begin()->size()), CV_64FC1);
  int r = 0;
  for (const auto& row : rows) {
    int c = 0;
    for (double v : row) phi.at<double>(r, c++) = v;
    ++r;
  }
  return phi;
}

// phi at pixel centres from the grid, and the same value `corner` at every pixel corner.
PhiAtPixel grid_phi(const cv::Mat& centres, double corner) {
  return [centres, corner](double x, double y) {
    if (x == std::floor(x)) return corner;
    return centres.at<double>(static_cast<int>(y), static_cast<int>(x));
  };
}

cv::Mat inside(const cv::Mat& phi) {
  cv::Mat mask;
  cv::compare(phi, 0.0, mask, cv::CMP_LT);
  return mask;
}

// Foreground components (8-connected) and holes (4-connected background away from the border): the
// convention of cv::findContours.
std::pair<int, int> mask_topology(const cv::Mat& mask) {
  cv::Mat labels, padded;
  const int foreground = cv::connectedComponents(mask != 0, labels, 8) - 1;
  cv::copyMakeBorder(mask == 0, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  return {foreground, cv::connectedComponents(padded, labels, 4) - 2};
}

}  // namespace

TEST_CASE("a diagonal contact is cleared exactly when phi puts the shared corner outside", "[render][topology]") {
  SECTION("corner outside: the pixel nearer the boundary goes") {
    const cv::Mat phi = phi_grid({{-1.0, 1.0}, {1.0, -0.2}});
    cv::Mat mask = inside(phi);
    CHECK(clear_diagonal_contacts(mask, grid_phi(phi, 0.2)) == 1);
    CHECK(mask.at<unsigned char>(0, 0) == 255);
    CHECK(mask.at<unsigned char>(1, 1) == 0);
  }
  SECTION("corner inside: the foreground runs through it, nothing changes") {
    const cv::Mat phi = phi_grid({{-1.0, 0.5}, {0.5, -0.2}});
    cv::Mat mask = inside(phi);
    CHECK(clear_diagonal_contacts(mask, grid_phi(phi, -0.05)) == 0);
    CHECK(cv::countNonZero(mask) == 2);
  }
  SECTION("the other diagonal") {
    const cv::Mat phi = phi_grid({{1.0, -0.1}, {-1.0, 1.0}});
    cv::Mat mask = inside(phi);
    CHECK(clear_diagonal_contacts(mask, grid_phi(phi, 0.0)) == 1);  // phi = 0 at the corner counts as outside
    CHECK(mask.at<unsigned char>(0, 1) == 0);
    CHECK(mask.at<unsigned char>(1, 0) == 255);
  }
  SECTION("a chain of contacts: clearing one exposes the next, and none is left") {
    // A diagonal line of inside pixels in an outside field: every contact's corner is outside.
    cv::Mat phi(6, 6, CV_64FC1, cv::Scalar(1.0));
    for (int k = 0; k < 6; ++k) phi.at<double>(k, k) = -0.1 * (k + 1);
    cv::Mat mask = inside(phi);
    clear_diagonal_contacts(mask, grid_phi(phi, 1.0));
    for (int r = 0; r + 1 < 6; ++r)
      for (int c = 0; c + 1 < 6; ++c)
        CHECK_FALSE((mask.at<unsigned char>(r, c) && mask.at<unsigned char>(r + 1, c + 1) &&
                     !mask.at<unsigned char>(r, c + 1) && !mask.at<unsigned char>(r + 1, c)));
    CHECK(mask.at<unsigned char>(5, 5) == 255);  // the deepest pixel of each pair stays
  }
}

// Two squares whose corners nearly meet between four pixel centres: pixel (19, 19) is in the first,
// (20, 20) in the second, the other two and the shared corner (20, 20) in neither. The contours are
// two rings; an 8-connected mask of phi < 0 alone would be one component. At radius 1 px the paper's
// model rounds each corner by an arc of 0.5 px, which leaves both pixel centres inside.
TEST_CASE("squares meeting at a corner stay two components in the mask", "[render][topology]") {
  const Ring first{{10.0, 10.0}, {19.8, 10.0}, {19.8, 19.8}, {10.0, 19.8}};
  const Ring second{{20.2, 20.2}, {31.0, 20.2}, {31.0, 31.0}, {20.2, 31.0}};
  Options options;
  options.model = Model::Paper;
  options.radius_px = 1.0;
  options.min_size_px = 0.1;  // the gap is 0.4 px wide
  const Result result = smooth_contours({first, second}, 40, 40, options);
  REQUIRE(result.contours.size() == 2);
  CHECK(result.mask.at<unsigned char>(19, 19) != result.mask.at<unsigned char>(20, 20));  // one was cleared
  CHECK(result.mask.at<unsigned char>(25, 25) == 255);
  CHECK(result.mask.at<unsigned char>(15, 15) == 255);
  CHECK(mask_topology(result.mask) == std::pair<int, int>{2, 0});
}

TEST_CASE("the sweeps clear the pixels that sweeps over every block clear", "[render][topology]") {
  // The sweeps skip the blocks whose top row does not change; on checkerboard-rich noise, with corners inside and
  // outside by a hash of the point, they must clear the same pixels, in the same number, as reading every block.
  const PhiAtPixel phi = [](double x, double y) {
    const double h = std::sin(12.9898 * x + 78.233 * y) * 43758.5453;
    return h - std::floor(h) - 0.3;  // in [-0.3, 0.7): most corners outside
  };
  const auto every_block = [&](cv::Mat& mask) {
    int cleared = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (int r = 0; r + 1 < mask.rows; ++r)
        for (int c = 0; c + 1 < mask.cols; ++c) {
          const unsigned char a = mask.at<unsigned char>(r, c), b = mask.at<unsigned char>(r, c + 1);
          const unsigned char d = mask.at<unsigned char>(r + 1, c), e = mask.at<unsigned char>(r + 1, c + 1);
          if (a != e || b != d || a == b || phi(c + 1.0, r + 1.0) < 0.0) continue;
          const cv::Point p = a ? cv::Point(c, r) : cv::Point(c + 1, r);
          const cv::Point q = a ? cv::Point(c + 1, r + 1) : cv::Point(c, r + 1);
          mask.at<unsigned char>(phi(p.x + 0.5, p.y + 0.5) >= phi(q.x + 0.5, q.y + 0.5) ? p : q) = 0;
          ++cleared, changed = true;
        }
    }
    return cleared;
  };
  for (const cv::Size size : {cv::Size(1, 5), cv::Size(5, 1), cv::Size(2, 2), cv::Size(9, 7), cv::Size(61, 43)})
    for (int trial = 0; trial < 4; ++trial) {
      cv::Mat noise(size, CV_8UC1);
      cv::RNG(40 + trial).fill(noise, cv::RNG::UNIFORM, 0, 256);
      cv::Mat mask = noise > 128, expected = mask.clone();
      INFO(size << " trial " << trial);
      const int cleared = clear_diagonal_contacts(mask, phi);
      CHECK(cleared == every_block(expected));
      CHECK(cv::countNonZero(mask != expected) == 0);
      if (size.area() > 1000) CHECK(cleared > 20);  // the noise has contacts to clear
    }
}
