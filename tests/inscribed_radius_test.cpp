// The exact inscribed radius of the radius estimate (src/front/inscribed_radius.cpp) against OpenCV's exact
// Euclidean distance transform, a second independent scheme: the same values at every label.
#include "front/inscribed_radius.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

using namespace curvesmooth;

TEST_CASE("largest_squared_distance is OpenCV's precise distance transform's largest value on each label",
          "[front][noise]") {
  int compared = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::mt19937 random(seed);
    const auto next = [&](int n) { return static_cast<int>(random() % n); };  // one draw per statement
    const int w = 1 + next(90);
    const int h = 1 + next(90);
    cv::Mat inside(h, w, CV_8UC1, cv::Scalar(seed % 3 == 0 ? 255 : 0));
    for (int k = 0; k < 8; ++k) {
      const int x = next(w), y = next(h), r = next(30);
      cv::circle(inside, {x, y}, r, cv::Scalar(seed % 3 == 0 ? 0 : 255), cv::FILLED);
    }
    for (int k = 0; k < w * h / 50; ++k) {
      const int x = next(w), y = next(h);
      inside.at<unsigned char>(y, x) ^= 255;
    }
    cv::Mat labels;
    const int count = cv::connectedComponents(inside, labels, 8, CV_32S);
    cv::Mat distance;
    cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const bool has_zero = cv::countNonZero(inside) < inside.rows * inside.cols;
    for (int label = 1; label < count; ++label) {
      float expected = 0.0f;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (labels.at<int>(y, x) == label) expected = std::max(expected, distance.at<float>(y, x));
      const long squared = largest_squared_distance(inside, labels == label);
      INFO("seed " << seed << ", " << w << " x " << h << ", label " << label);
      CHECK(largest_squared_distance(inside, labels == label, 2) == squared);  // a team shares one transform
      CHECK(largest_squared_distance(inside, labels == label, 3) == squared);
      if (!has_zero) {
        CHECK(squared == -1);
        continue;
      }
      CHECK(float(std::sqrt(double(squared))) == expected);
      ++compared;
    }
    CHECK(largest_squared_distance(inside, labels == count) == -1);  // no pixel has that label
  }
  CHECK(compared > 200);
}

TEST_CASE("largest_squared_distance: by brute force on a disk and a band, nothing beyond the image",
          "[front][noise]") {
  cv::Mat inside(41, 61, CV_8UC1, cv::Scalar(0));
  cv::circle(inside, {20, 20}, 10, cv::Scalar(255), cv::FILLED);
  inside(cv::Rect(40, 0, 21, 41)).setTo(255);  // a band against the right side, 21 px wide
  cv::Mat labels;
  REQUIRE(cv::connectedComponents(inside, labels, 8, CV_32S) == 3);
  const auto brute_force = [&](int label) {
    long largest = -1;
    for (int y = 0; y < inside.rows; ++y)
      for (int x = 0; x < inside.cols; ++x) {
        if (labels.at<int>(y, x) != label) continue;
        long nearest = -1;
        for (int v = 0; v < inside.rows; ++v)
          for (int u = 0; u < inside.cols; ++u)
            if (inside.at<unsigned char>(v, u) == 0) {
              const long d = static_cast<long>(u - x) * (u - x) + static_cast<long>(v - y) * (v - y);
              nearest = nearest < 0 ? d : std::min(nearest, d);
            }
        largest = std::max(largest, nearest);
      }
    return largest;
  };
  const int disk = labels.at<int>(20, 20), band = labels.at<int>(0, 50);
  CHECK(largest_squared_distance(inside, labels == disk) == brute_force(disk));
  CHECK(largest_squared_distance(inside, labels == disk) >= 100);
  // The band's farthest pixels are on the image's right side, 21 px from column 39: the outside is no zero pixel.
  CHECK(largest_squared_distance(inside, labels == band) == 21 * 21);
  CHECK(brute_force(band) == 21 * 21);
}

TEST_CASE("largest_squared_distance on a strip longer than 2^14 px (integer intersections) is OpenCV's too",
          "[front][noise]") {
  cv::Mat inside(3, 20000, CV_8UC1, cv::Scalar(255));
  for (const int x : {5, 700, 701, 9000, 16500, 19999}) inside.at<unsigned char>(1, x) = 0;
  inside.at<unsigned char>(0, 12000) = 0;
  cv::Mat labels, distance;
  const int count = cv::connectedComponents(inside, labels, 8, CV_32S);
  cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double expected = 0.0;
  cv::minMaxLoc(distance, nullptr, &expected);
  REQUIRE(count == 2);  // one 8-connected label around the zeros
  CHECK(float(std::sqrt(double(largest_squared_distance(inside, labels == 1)))) == float(expected));
  // The widest gap, 701 to 9000: its middle column 4850 is 4149 from both ends, one row off the zeros.
  CHECK(largest_squared_distance(inside, labels == 1) == 4149L * 4149L + 1);
}

TEST_CASE("smallest_squared_distance is the least squared distance to a zero pixel over the region, by brute force",
          "[front][noise]") {
  // What the isolated-speck rule reads: from the other components' pixels (the region) to a speck (the zeros).
  for (unsigned seed = 0; seed < 60; ++seed) {
    std::mt19937 random(seed);
    const auto next = [&](int n) { return static_cast<int>(random() % n); };
    const int w = 1 + next(40), h = 1 + next(40);
    cv::Mat zeros(h, w, CV_8UC1, cv::Scalar(255)), region(h, w, CV_8UC1, cv::Scalar(0));
    for (int k = 0; k < 1 + next(4); ++k) zeros.at<unsigned char>(next(h), next(w)) = 0;
    for (int k = 0; k < next(12); ++k) region.at<unsigned char>(next(h), next(w)) = 255;
    if (seed % 7 == 0) zeros.setTo(255);  // no zero pixel at all
    long expected = -1;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (region.at<unsigned char>(y, x) == 0) continue;
        for (int v = 0; v < h; ++v)
          for (int u = 0; u < w; ++u)
            if (zeros.at<unsigned char>(v, u) == 0) {
              const long d = long(x - u) * (x - u) + long(y - v) * (y - v);
              if (expected < 0 || d < expected) expected = d;
            }
      }
    INFO("seed " << seed << ", " << w << " x " << h);
    CHECK(smallest_squared_distance(zeros, region) == expected);
    CHECK(smallest_squared_distance(zeros, region, 2) == expected);
  }
}

TEST_CASE("no_zero_within and largest_squared_distance_below against brute force: what they prove holds",
          "[front][noise]") {
  int disks_proved = 0, regions_proved = 0;
  for (unsigned seed = 0; seed < 60; ++seed) {
    std::mt19937 random(seed);
    const auto next = [&](int n) { return static_cast<int>(random() % n); };
    const int w = 1 + next(120), h = 1 + next(120);
    cv::Mat inside(h, w, CV_8UC1, cv::Scalar(0));
    for (int k = 0; k < 4; ++k) cv::circle(inside, {next(w), next(h)}, next(60), cv::Scalar(255), cv::FILLED);
    for (int k = 0; k < next(3) * w * h / 400; ++k) inside.at<unsigned char>(next(h), next(w)) = 0;  // pinholes
    // The squared distance from every pixel to its nearest zero pixel, by brute force (-1: none in the image).
    std::vector<std::pair<int, int>> zeros;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (inside.at<unsigned char>(y, x) == 0) zeros.push_back({x, y});
    const auto nearest = [&](int x, int y) {
      long best = -1;
      for (const auto& [zx, zy] : zeros) {
        const long d = long(zx - x) * (zx - x) + long(zy - y) * (zy - y);
        if (best < 0 || d < best) best = d;
      }
      return best;
    };
    // A disk at a pixel: no zero pixel at a squared distance below S exactly when its nearest one is at least S away.
    for (int k = 0; k < 30; ++k) {
      const int x = next(w), y = next(h);
      const long squared = 1 + next(2000), d = nearest(x, y);
      INFO("seed " << seed << ", pixel " << x << ", " << y << ", S " << squared);
      const bool expected = d < 0 || d >= squared;
      CHECK(no_zero_within(inside, {x, y}, squared) == expected);
      disks_proved += expected && d >= 0;
    }
    // Each component: proved below S only when its largest squared distance is below S.
    cv::Mat labels;
    const int count = cv::connectedComponents(inside, labels, 8, CV_32S);
    for (int label = 1; label < count; ++label) {
      long largest = -1;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (labels.at<int>(y, x) == label) largest = std::max(largest, nearest(x, y));
      for (const long squared : {1L, 4L, 50L, 300L, 1000L, 5000L, largest, largest + 1, 4 * largest + 40}) {
        INFO("seed " << seed << ", label " << label << ", largest " << largest << ", S " << squared);
        const bool proved = largest_squared_distance_below(inside, labels == label, squared);
        if (proved) CHECK((largest >= 0 && largest < squared));
        regions_proved += proved;
      }
    }
  }
  // A lone zero pixel at every offset of squared length d: the disk of S = d holds it not, S = d + 1 does.
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx) {
      if (dx == 0 && dy == 0) continue;
      cv::Mat inside(15, 15, CV_8UC1, cv::Scalar(255));
      inside.at<unsigned char>(7 + dy, 7 + dx) = 0;
      const long d = long(dx) * dx + long(dy) * dy;
      INFO("zero at " << dx << ", " << dy);
      CHECK(no_zero_within(inside, {7, 7}, d));
      CHECK_FALSE(no_zero_within(inside, {7, 7}, d + 1));
    }
  CHECK(disks_proved > 100);  // both proofs found what they may
  CHECK(regions_proved > 100);
}
