#include "front/pixel_components.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <opencv2/imgproc.hpp>

#include <array>
#include <random>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

// run_components against OpenCV's labels: the same partition of the non-zero pixels (each component's runs carry one
// label, a different one for each component), the runs cover the non-zero pixels exactly, and the components are
// numbered in the order of their first runs (OpenCV's 8-connected labels go by 2 x 2 blocks instead).
void check_runs_against_opencv(const cv::Mat& image, int connectivity) {
  cv::Mat labels;
  const int count = cv::connectedComponents(image, labels, connectivity, CV_32S);
  const RunComponents found = run_components(image, connectivity);
  REQUIRE(found.count == count - 1);
  std::vector<int> label_of(found.count, -1), component_of(count, -1);
  long covered = 0;
  bool same = true;
  int next = 0;
  for (std::size_t k = 0; k < found.runs.size(); ++k) {
    const RunComponents::Run& run = found.runs[k];
    const int c = found.component[k];
    if (c == next) ++next;
    same = same && c < next;  // a new component is the next number
    covered += run.x1 - run.x0;
    for (int x = run.x0; x < run.x1; ++x) {
      const int label = labels.at<int>(run.y, x);
      if (label_of[c] < 0 && component_of[label] < 0) label_of[c] = label, component_of[label] = c;
      same = same && label_of[c] == label && component_of[label] == c;
    }
  }
  CHECK(same);
  CHECK(covered == cv::countNonZero(image));
}

// components_at_least against OpenCV's labels and areas: 255 exactly at the components of at least min_area.
void check_large_against_opencv(const cv::Mat& image, int connectivity, double min_area) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(image, labels, stats, centroids, connectivity, CV_32S);
  cv::Mat expected(image.size(), CV_8UC1, cv::Scalar(0));
  for (int label = 1; label < count; ++label)
    if (stats.at<int>(label, cv::CC_STAT_AREA) >= min_area) expected.setTo(255, labels == label);
  expected.setTo(0, image == 0);  // label 0 is the zero pixels
  CHECK(cv::countNonZero(components_at_least(image, connectivity, min_area) != expected) == 0);
}

}  // namespace

TEST_CASE("run_components are OpenCV's components; components_at_least keeps exactly those of at least an area",
          "[front][components]") {
  cv::RNG rng(20261224);
  for (const int connectivity : {4, 8})
    for (const double density : {0.05, 0.3, 0.5, 0.7, 0.97})
      for (const cv::Size size : {cv::Size(1, 1), cv::Size(7, 1), cv::Size(1, 9), cv::Size(64, 48), cv::Size(301, 203)})
        for (const double min_area : {0.0, 1.0, 2.5, 7.0, 40.0}) {
          cv::Mat noise(size, CV_32FC1);
          rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
          const cv::Mat image = noise < density;
          INFO("connectivity " << connectivity << ", density " << density << ", " << size.width << " x "
                               << size.height << ", min area " << min_area);
          check_large_against_opencv(image, connectivity, min_area);
          if (min_area == 0.0) check_runs_against_opencv(image, connectivity);
        }
  // Shapes whose runs join only through rows below them (a U and a W), and corner contacts.
  cv::Mat shapes(60, 80, CV_8UC1, cv::Scalar(0));
  cv::rectangle(shapes, {5, 5}, {8, 40}, cv::Scalar(255), cv::FILLED);
  cv::rectangle(shapes, {20, 5}, {23, 40}, cv::Scalar(255), cv::FILLED);
  cv::rectangle(shapes, {5, 41}, {23, 44}, cv::Scalar(255), cv::FILLED);  // the U's base joins its arms at the end
  for (int k = 0; k < 10; ++k) shapes.at<unsigned char>(10 + k, 40 + k) = 255;  // a diagonal line: 8-connected only
  for (const int connectivity : {4, 8})
    for (const double min_area : {1.0, 2.0, 10.0, 200.0}) check_large_against_opencv(shapes, connectivity, min_area);
  for (const int connectivity : {4, 8}) check_runs_against_opencv(shapes, connectivity);
}

TEST_CASE("run_components reads any non-zero value as inside (or any zero, asked for), eight pixels at a time or one", "[front]") {
  // Values 0 to 3 at random on rows of every length around a word: the same runs as the 0 / 255 mask of them.
  std::mt19937 random(4);
  for (int width = 1; width <= 40; ++width) {
    cv::Mat image(5, width, CV_8UC1);
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < width; ++x) image.at<unsigned char>(y, x) = static_cast<unsigned char>(random() % 4 == 0 ? 0 : random() % 3 + 1);
    if (width % 5 == 0) image.row(2).setTo(7);  // a row without a zero
    // The runs read one pixel at a time, by hand.
    std::vector<std::array<int, 3>> expected;
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < width; ++x)
        if (image.at<unsigned char>(y, x) != 0 && (x == 0 || image.at<unsigned char>(y, x - 1) == 0)) {
          int end = x;
          while (end < width && image.at<unsigned char>(y, end) != 0) ++end;
          expected.push_back({y, x, end});
        }
    const RunComponents mixed = run_components(image, 8);
    REQUIRE(mixed.runs.size() == expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      CHECK(mixed.runs[k].y == expected[k][0]);
      CHECK(mixed.runs[k].x0 == expected[k][1]);
      CHECK(mixed.runs[k].x1 == expected[k][2]);
    }
    check_runs_against_opencv(image != 0, 8);
    // The zero pixels' runs: those of the inverted mask, with the same components.
    for (const int connectivity : {4, 8}) {
      const RunComponents zeros = run_components(image, connectivity, RunPixels::Zero);
      const RunComponents inverted = run_components(image == 0, connectivity);
      REQUIRE(zeros.runs.size() == inverted.runs.size());
      CHECK(zeros.count == inverted.count);
      for (std::size_t k = 0; k < zeros.runs.size(); ++k) {
        CHECK(zeros.runs[k].y == inverted.runs[k].y);
        CHECK(zeros.runs[k].x0 == inverted.runs[k].x0);
        CHECK(zeros.runs[k].x1 == inverted.runs[k].x1);
        CHECK(zeros.component[k] == inverted.component[k]);
      }
    }
  }
}

TEST_CASE("run_components on a team finds the serial runs and components, on any number of threads",
          "[front][components][threads]") {
  // Above the size whose rows go to the team; empty rows where the threads' ranges meet, and components across them.
  cv::RNG rng(20261225);
  cv::Mat noise(1030, 1100, CV_32FC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat image = noise < 0.4;
  image.rowRange(510, 520).setTo(0);
  image.rowRange(340, 345).setTo(0);
  cv::rectangle(image, {100, 300}, {140, 700}, cv::Scalar(255), cv::FILLED);
  const auto on = [&](int threads) {
    const int team = omp_get_max_threads();
    omp_set_num_threads(threads);
    RunComponents found = run_components(image, 8);
    omp_set_num_threads(team);
    return found;
  };
  const RunComponents serial = on(1);
  for (const int threads : {2, 3}) {
    const RunComponents found = on(threads);
    INFO(threads << " threads");
    REQUIRE(found.runs.size() == serial.runs.size());
    bool same = found.count == serial.count && found.component == serial.component;
    for (std::size_t k = 0; k < found.runs.size(); ++k)
      same = same && found.runs[k].y == serial.runs[k].y && found.runs[k].x0 == serial.runs[k].x0 &&
             found.runs[k].x1 == serial.runs[k].x1;
    CHECK(same);
  }
  const int team = omp_get_max_threads();
  omp_set_num_threads(2);
  check_runs_against_opencv(image, 8);
  check_runs_against_opencv(image, 4);
  omp_set_num_threads(team);
}
