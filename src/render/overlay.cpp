#include <curvesmooth/errors.hpp>
#include <curvesmooth/render.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

namespace curvesmooth {

namespace {

constexpr int kShiftBits = 8;  // cv::polylines fixed point: coordinates carry 8 fractional bits

// Any image -> CV_8UC3 for drawing on.
cv::Mat to_bgr8(const cv::Mat& image) {
  cv::Mat colour = image;
  if (image.channels() == 2) {  // grey + alpha
    std::vector<cv::Mat> planes;
    cv::split(image, planes);
    cv::Mat bgra;
    cv::merge(std::vector<cv::Mat>{planes[0], planes[0], planes[0], planes[1]}, bgra);
    colour = bgra;
  }
  cv::Mat scaled;
  if (colour.depth() == CV_8U) {
    scaled = colour;
  } else {
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(colour.reshape(1), &lo, &hi);
    const double gain = hi > lo ? 255.0 / (hi - lo) : 0.0;
    colour.convertTo(scaled, CV_8U, gain, -lo * gain);
  }
  cv::Mat bgr;
  if (scaled.channels() == 1) {
    cv::cvtColor(scaled, bgr, cv::COLOR_GRAY2BGR);
  } else if (scaled.channels() == 3) {
    bgr = scaled.clone();
  } else {  // BGRA: composite over white
    cv::Mat planes[4];
    cv::split(scaled, planes);
    cv::Mat alpha, inverse;
    planes[3].convertTo(alpha, CV_32F, 1.0 / 255.0);
    std::vector<cv::Mat> out(3);
    for (int k = 0; k < 3; ++k) {
      cv::Mat channel;
      planes[k].convertTo(channel, CV_32F);
      channel = channel.mul(alpha) + 255.0 * (1.0 - alpha);
      channel.convertTo(out[k], CV_8U);
    }
    cv::merge(out, bgr);
  }
  return bgr;
}

void draw(cv::Mat& canvas, const std::vector<Contour>& contours, const cv::Scalar& colour, int thickness, int scale) {
  const double unit = static_cast<double>(1 << kShiftBits);
  std::vector<std::vector<cv::Point>> polylines;
  polylines.reserve(contours.size());
  for (const Contour& contour : contours) {
    if (contour.points.size() < 2) continue;
    std::vector<cv::Point> line;
    line.reserve(contour.points.size());
    // Pixel coordinates put centres at c + 0.5; OpenCV puts them at integers (after scaling).
    for (const Point2& p : contour.points)
      line.emplace_back(static_cast<int>(std::lround((p.x * scale - 0.5) * unit)),
                        static_cast<int>(std::lround((p.y * scale - 0.5) * unit)));
    polylines.push_back(std::move(line));
  }
  if (!polylines.empty()) cv::polylines(canvas, polylines, true, colour, thickness, cv::LINE_AA, kShiftBits);
}

}  // namespace

cv::Mat draw_overlay(const cv::Mat& image, const std::vector<Contour>& input, const std::vector<Contour>& smoothed,
                     const OverlayStyle& style) {
  if (image.empty()) throw InvalidInput("image is empty");
  if (image.channels() > 4)
    throw InvalidInput("image must have 1 to 4 channels, got " + std::to_string(image.channels()));
  if (style.thickness_px < 1 || style.thickness_px > 64)
    throw InvalidInput("overlay thickness must be in [1, 64], got " + std::to_string(style.thickness_px));
  if (style.scale < 1 || style.scale > 64)
    throw InvalidInput("overlay scale must be in [1, 64], got " + std::to_string(style.scale));
  if (!(style.image_gain >= 0.0 && style.image_gain <= 1.0))
    throw InvalidInput("overlay image gain must be in [0, 1], got " + std::to_string(style.image_gain));
  cv::Mat canvas = to_bgr8(image);
  if (style.image_gain != 1.0) canvas.convertTo(canvas, CV_8U, style.image_gain);
  if (style.scale > 1) cv::resize(canvas, canvas, cv::Size(), style.scale, style.scale, cv::INTER_NEAREST);
  draw(canvas, input, style.input_colour, style.thickness_px, style.scale);
  draw(canvas, smoothed, style.smoothed_colour, style.thickness_px, style.scale);
  return canvas;
}

}  // namespace curvesmooth
