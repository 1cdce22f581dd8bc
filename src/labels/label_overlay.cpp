#include <curvesmooth/errors.hpp>
#include <curvesmooth/labels.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace curvesmooth {

namespace {

constexpr int kShiftBits = 8;  // cv::line / cv::polylines fixed point, as in draw_overlay

// Pixel coordinates (centre at c + 0.5) at `scale` -> OpenCV's fixed point (centres at integers).
cv::Point fixed_point(double x, double y, int scale) {
  const double unit = static_cast<double>(1 << kShiftBits);
  return {static_cast<int>(std::lround((x * scale - 0.5) * unit)),
          static_cast<int>(std::lround((y * scale - 0.5) * unit))};
}

}  // namespace

cv::Scalar label_colour(int label) {
  // Golden-ratio hues spread consecutive ids around the colour wheel; full saturation and value.
  const double golden = 0.618033988749895;
  double hue = std::fmod(0.11 + golden * static_cast<double>(static_cast<unsigned>(label)), 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 230, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b v = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(v[0], v[1], v[2]);
}

cv::Mat draw_label_overlay(const cv::Mat& image, const cv::Mat& input_labels, const LabelResult& result,
                           const OverlayStyle& style) {
  if (input_labels.size() != image.size() || input_labels.channels() != 1)
    throw InvalidInput("input labels must be single-channel and of the image's size");
  cv::Mat canvas = draw_overlay(image, {}, {}, style);  // the base picture, with style checked
  const int scale = style.scale, thickness = style.thickness_px;
  cv::Mat labels;
  input_labels.convertTo(labels, CV_32S);
  // The input boundary: every pixel edge between two different labels (background included).
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels.ptr<int>(r);
    const int* below = r + 1 < labels.rows ? labels.ptr<int>(r + 1) : nullptr;
    for (int c = 0; c < labels.cols; ++c) {
      if (c + 1 < labels.cols && row[c] != row[c + 1])
        cv::line(canvas, fixed_point(c + 1, r, scale), fixed_point(c + 1, r + 1, scale), style.input_colour,
                 thickness, cv::LINE_AA, kShiftBits);
      if (below && row[c] != below[c])
        cv::line(canvas, fixed_point(c, r + 1, scale), fixed_point(c + 1, r + 1, scale), style.input_colour,
                 thickness, cv::LINE_AA, kShiftBits);
    }
  }
  for (const LabelContour& labelled : result.contours) {
    if (labelled.contour.points.size() < 2) continue;
    std::vector<cv::Point> line;
    line.reserve(labelled.contour.points.size());
    for (const Point2& p : labelled.contour.points) line.push_back(fixed_point(p.x, p.y, scale));
    cv::polylines(canvas, std::vector<std::vector<cv::Point>>{line}, true, label_colour(labelled.label), thickness,
                  cv::LINE_AA, kShiftBits);
  }
  return canvas;
}

}  // namespace curvesmooth
