#include "front/pixel_components.hpp"

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <string>

using namespace curvesmooth;

namespace {

// pixel_components against OpenCV's own connectedComponentsWithStats: the same labels, areas and boxes.
void check_against_opencv(const cv::Mat& image, int connectivity) {
  const PixelComponents found = pixel_components(image, connectivity);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(image, labels, stats, centroids, connectivity, CV_32S);
  REQUIRE(found.count() == count);
  REQUIRE(cv::countNonZero(found.labels != labels) == 0);
  const int first = cv::countNonZero(image) == static_cast<int>(image.total()) ? 1 : 0;  // no zero pixel: no label 0
  for (int label = first; label < count; ++label) {
    INFO("label " << label << " of " << count);
    const PixelComponent& c = found.components[label];
    CHECK(c.area == stats.at<int>(label, cv::CC_STAT_AREA));
    CHECK(c.box == cv::Rect(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                            stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT)));
  }
}

}  // namespace

TEST_CASE("pixel components match OpenCV's labels, areas and boxes", "[front][components]") {
  cv::RNG rng(20261223);
  for (const int connectivity : {4, 8}) {
    for (const double density : {0.05, 0.3, 0.5, 0.7, 0.97}) {
      for (const cv::Size size : {cv::Size(1, 1), cv::Size(7, 1), cv::Size(1, 9), cv::Size(64, 48), cv::Size(301, 203)}) {
        cv::Mat noise(size, CV_32FC1);
        rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
        const cv::Mat image = noise < density;
        INFO("connectivity " << connectivity << ", density " << density << ", " << size.width << " x " << size.height);
        check_against_opencv(image, connectivity);
      }
    }
  }
}

TEST_CASE("pixel components of shapes: rings, touching corners, empty and full images", "[front][components]") {
  cv::Mat shapes(120, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(shapes, {50, 50}, 30, cv::Scalar(255), 6);          // a ring: one component around a hole
  cv::rectangle(shapes, {100, 10}, {120, 30}, cv::Scalar(255), cv::FILLED);
  cv::rectangle(shapes, {121, 31}, {140, 50}, cv::Scalar(255), cv::FILLED);  // meets the square at a corner only
  shapes(cv::Rect(0, 119, 160, 1)).setTo(255);                    // the bottom row
  for (const int connectivity : {4, 8}) {
    check_against_opencv(shapes, connectivity);
    check_against_opencv(~shapes, connectivity);
    check_against_opencv(cv::Mat(30, 40, CV_8UC1, cv::Scalar(0)), connectivity);
    check_against_opencv(cv::Mat(30, 40, CV_8UC1, cv::Scalar(255)), connectivity);
  }
  // Corner contact: two components with 4-connectivity, one with 8.
  CHECK(pixel_components(shapes(cv::Rect(95, 5, 50, 50)), 4).count() == 3);
  CHECK(pixel_components(shapes(cv::Rect(95, 5, 50, 50)), 8).count() == 2);
  // A ring's box is its outer circle's; its area, the pixels drawn.
  const PixelComponents ring = pixel_components(shapes(cv::Rect(0, 0, 90, 90)), 8);
  REQUIRE(ring.count() == 2);
  CHECK(ring.components[1].area == cv::countNonZero(shapes(cv::Rect(0, 0, 90, 90))));
  CHECK(ring.components[1].box == cv::boundingRect(shapes(cv::Rect(0, 0, 90, 90))));
}
