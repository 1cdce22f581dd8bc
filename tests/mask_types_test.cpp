// What smooth() and mask_contours() accept as a mask (issue 17): every single-channel depth, with
// foreground non-zero for integers and > 0.5 for floats; errors name the type, not OpenCV's depth code.
#include <curvesmooth/curvesmooth.hpp>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <limits>

using namespace curvesmooth;

namespace {

// A disk and a square on a 64 x 48 background: two components with curved and straight sides.
cv::Mat shapes_mask() {
  cv::Mat mask(48, 64, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {20, 24}, 11, cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(40, 12, 14, 20), cv::Scalar(255), cv::FILLED);
  return mask;
}

void require_same(const Result& a, const Result& b) {
  REQUIRE(cv::countNonZero(a.mask != b.mask) == 0);
  REQUIRE(a.contours.size() == b.contours.size());
  for (std::size_t k = 0; k < a.contours.size(); ++k) {
    REQUIRE(a.contours[k].points.size() == b.contours[k].points.size());
    for (std::size_t i = 0; i < a.contours[k].points.size(); ++i) {
      REQUIRE(a.contours[k].points[i].x == b.contours[k].points[i].x);
      REQUIRE(a.contours[k].points[i].y == b.contours[k].points[i].y);
    }
  }
}

}  // namespace

TEST_CASE("every integer depth gives the 8-bit mask's result, foreground = non-zero", "[smooth][mask]") {
  const cv::Mat mask = shapes_mask();
  Options options;
  options.radius_px = 3.0;
  const Result reference = smooth(mask, options);
  REQUIRE(reference.contours.size() == 2);
  // Foreground values that an 8-bit compare would miss: negative, above 255, the extremes.
  const struct {
    int depth;
    double value;
  } cases[] = {{CV_8S, -1}, {CV_16U, 65535}, {CV_16S, -32768}, {CV_32S, std::numeric_limits<int>::min()},
               {CV_32S, 100000}};
  for (const auto& c : cases) {
    cv::Mat typed(mask.size(), CV_MAKETYPE(c.depth, 1), cv::Scalar(0));
    typed.setTo(cv::Scalar(c.value), mask);
    require_same(smooth(typed, options), reference);
    REQUIRE(mask_contours(typed).size() == mask_contours(mask).size());
  }
}

TEST_CASE("float and double masks: foreground where > 0.5, NaN is background", "[smooth][mask]") {
  const cv::Mat mask = shapes_mask();
  Options options;
  options.radius_px = 3.0;
  const Result reference = smooth(mask, options);
  for (const int depth : {CV_32F, CV_64F}) {
    // A probability map: 0.9 inside, 0.2 outside, and exactly 0.5 (not foreground) in a band of the
    // background; a NaN pixel in the background must not change the result.
    cv::Mat map(mask.size(), CV_MAKETYPE(depth, 1), cv::Scalar(0.2));
    map.setTo(cv::Scalar(0.9), mask);
    map(cv::Rect(0, 0, 8, 48)).setTo(cv::Scalar(0.5));
    if (depth == CV_32F) map.at<float>(45, 60) = std::numeric_limits<float>::quiet_NaN();
    else map.at<double>(45, 60) = std::numeric_limits<double>::quiet_NaN();
    require_same(smooth(map, options), reference);
  }
}

TEST_CASE("a multi-channel mask is refused with its type named", "[smooth][mask]") {
  const cv::Mat colour(16, 16, CV_8UC3, cv::Scalar(0, 0, 0));
  CHECK_THROWS_AS(smooth(colour), InvalidInput);
  CHECK_THROWS_WITH(smooth(colour), Catch::Contains("CV_8UC3"));
  CHECK_THROWS_WITH(mask_contours(cv::Mat(4, 4, CV_32FC2, cv::Scalar(0))), Catch::Contains("CV_32FC2"));
  CHECK_THROWS_AS(smooth(cv::Mat()), InvalidInput);
}
