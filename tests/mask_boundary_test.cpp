#include "front/mask_boundary.hpp"
#include "geometry/rings.hpp"
#include "level_set/signed_distance.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>


using namespace curvesmooth;

namespace {
// Every pixel centre's sign under the even-odd rule must equal the mask (SPEC.md section 4).
void check_round_trip(const cv::Mat& mask) {
  const std::vector<Polyline> rings = mask_boundary(mask);
  const EvenOddRule rule(rings);
  int mismatches = 0;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (rule.inside({c + 0.5, r + 0.5}) != (mask.at<unsigned char>(r, c) != 0)) ++mismatches;
  CHECK(mismatches == 0);
}
}  // namespace

TEST_CASE("a single pixel gives one positive unit square", "[front][boundary]") {
  cv::Mat mask(5, 5, CV_8UC1, cv::Scalar(0));
  mask.at<unsigned char>(2, 3) = 255;
  const std::vector<Polyline> rings = mask_boundary(mask);
  REQUIRE(rings.size() == 1);
  CHECK(rings[0].size() == 4);
  CHECK(twice_signed_area(rings[0]) == Approx(2.0));
}

TEST_CASE("a ring with a hole gives an outer ring and a negative hole", "[front][boundary]") {
  cv::Mat mask(10, 10, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(2, 2, 6, 6), cv::Scalar(255), cv::FILLED);
  mask.at<unsigned char>(4, 4) = 0;
  const std::vector<Polyline> rings = mask_boundary(mask);
  REQUIRE(rings.size() == 2);
  double areas[2] = {twice_signed_area(rings[0]) / 2, twice_signed_area(rings[1]) / 2};
  std::sort(areas, areas + 2);
  CHECK(areas[0] == Approx(-1.0));
  CHECK(areas[1] == Approx(36.0));
  check_round_trip(mask);
}

TEST_CASE("diagonal neighbours become two rings touching at a corner", "[front][boundary]") {
  cv::Mat mask(4, 4, CV_8UC1, cv::Scalar(0));
  mask.at<unsigned char>(1, 1) = 255;
  mask.at<unsigned char>(2, 2) = 255;
  const std::vector<Polyline> rings = mask_boundary(mask);
  CHECK(rings.size() == 2);
  check_round_trip(mask);
}

TEST_CASE("random masks round-trip exactly through their boundary rings", "[front][boundary][sign]") {
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat noise(37, 53, CV_8UC1);
    cv::RNG(11 + trial).fill(noise, cv::RNG::UNIFORM, 0, 256);  // seeded: the same masks on every run
    cv::Mat mask = noise > 128;  // salt and pepper, foreground touching the border
    INFO("trial " << trial);
    check_round_trip(mask);
  }
}

namespace {
// The rings traced from edges marked pixel by pixel, each foreground pixel's four edges with the foreground on their
// left (the formulation mask_boundary marks row by row of vertices): the same rings, points and order.
std::vector<Polyline> boundary_pixel_by_pixel(const cv::Mat& mask) {
  const int w = mask.cols, h = mask.rows, stride = w + 1;
  auto fg = [&](int c, int r) { return c >= 0 && r >= 0 && c < w && r < h && mask.at<std::uint8_t>(r, c) != 0; };
  std::vector<std::uint8_t> out(static_cast<std::size_t>(stride) * (h + 1), 0);
  auto at = [&](int x, int y) -> std::uint8_t& { return out[static_cast<std::size_t>(y) * stride + x]; };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!fg(c, r)) continue;
      if (!fg(c, r - 1)) at(c, r) |= 1;
      if (!fg(c + 1, r)) at(c + 1, r) |= 2;
      if (!fg(c, r + 1)) at(c + 1, r + 1) |= 4;
      if (!fg(c - 1, r)) at(c, r + 1) |= 8;
    }
  const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
  std::vector<Polyline> rings;
  for (int y0 = 0; y0 <= h; ++y0)
    for (int x0 = 0; x0 <= w; ++x0)
      while (at(x0, y0) != 0) {
        int d0 = 0;
        while (!(at(x0, y0) & (1 << d0))) ++d0;
        at(x0, y0) &= static_cast<std::uint8_t>(~(1 << d0));
        Polyline ring{{double(x0), double(y0)}};
        int x = x0 + dx[d0], y = y0 + dy[d0], direction = d0;
        for (;;) {
          const bool at_start = x == x0 && y == y0;
          int next = -1;
          for (int d : {(direction + 1) % 4, direction, (direction + 3) % 4})
            if ((at(x, y) & (1 << d)) || (at_start && d == d0)) {
              next = d;
              break;
            }
          REQUIRE(next >= 0);
          if (at_start && next == d0) {
            if (direction == d0) ring.erase(ring.begin());
            break;
          }
          at(x, y) &= static_cast<std::uint8_t>(~(1 << next));
          if (next != direction) ring.push_back({double(x), double(y)});
          direction = next;
          x += dx[next], y += dy[next];
        }
        rings.push_back(std::move(ring));
      }
  return rings;
}

void check_same_rings(const cv::Mat& mask) {
  const std::vector<Polyline> rings = mask_boundary(mask), expected = boundary_pixel_by_pixel(mask);
  REQUIRE(rings.size() == expected.size());
  for (std::size_t k = 0; k < rings.size(); ++k) {
    REQUIRE(rings[k].size() == expected[k].size());
    for (std::size_t i = 0; i < rings[k].size(); ++i) {
      CHECK(rings[k][i].x == expected[k][i].x);
      CHECK(rings[k][i].y == expected[k][i].y);
    }
  }
}
}  // namespace

TEST_CASE("the rings are those of the edges marked pixel by pixel", "[front][boundary]") {
  // Salt and pepper (every kind of vertex), blobs with holes, values other than 255, masks of one row or column,
  // and masks above the size marked on all threads.
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(1, 9), cv::Size(9, 1), cv::Size(37, 53), cv::Size(700, 420)}) {
    for (int trial = 0; trial < 3; ++trial) {
      cv::Mat noise(size, CV_8UC1);
      cv::RNG(100 + trial).fill(noise, cv::RNG::UNIFORM, 0, 256);
      INFO(size << " trial " << trial);
      check_same_rings(noise > 128);
      cv::Mat blobs;
      cv::GaussianBlur(noise, blobs, cv::Size(0, 0), 3.0);
      check_same_rings(blobs > 128);
      check_same_rings(noise & cv::Scalar(7));  // foreground of any non-zero value
    }
  }
}
