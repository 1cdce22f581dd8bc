#include <curvesmooth/errors.hpp>
#include <curvesmooth/render.hpp>
#include <curvesmooth/smooth.hpp>

#include "critical_radius.hpp"
#include "front/data_mask.hpp"
#include "front/foreground.hpp"
#include "front/mask_boundary.hpp"
#include "model/auto_radius.hpp"
#include "model/model.hpp"
#include "model/model_data.hpp"
#include "output/finished_result.hpp"
#include "pixel_budget.hpp"
#include "seconds_since.hpp"
#include "thread_scope.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

namespace curvesmooth {

namespace {

// The --radius auto estimate (model/auto_radius.hpp) into the result's report.
void record_estimate(const SmoothReport& estimate, SmoothReport& report) {
  report.radius_auto = estimate.radius_auto;
  report.noise_boundary_px = estimate.noise_boundary_px;
  report.noise_speck_px = estimate.noise_speck_px;
}

Result trivial_result(const cv::Mat& binary, double lambda, bool full) {
  Result result;
  result.mask = binary.clone();
  if (full) {
    const double w = binary.cols, h = binary.rows;
    result.contours.push_back(Contour{{{0, 0}, {w, 0}, {w, h}, {0, h}}, false, -1});
  }
  result.report.stop = StopReason::Trivial;
  result.report.lambda = lambda;
  result.report.radius_px = critical_radius_px(lambda, 1.0 / std::max(binary.cols, binary.rows));
  return result;
}

Result smooth_normalized(const std::vector<Polyline>& curves_px, int width, int height, double lambda,
                         const Options& options, const ModelData& data) {
  const double pixel = 1.0 / std::max(width, height);
  LevelSetSolution solution =
      run_model(scaled(curves_px, pixel), width * pixel, height * pixel, pixel, lambda, options, data.floor,
                PhiReadout::NearZeroSet);  // finished_result reads phi's sign, and its values where the zero set passes
  solution.report.thin_parts = data.thin_parts;
  solution.report.specks_cleared = data.cleared.components + data.cleared.holes;
  Result result = finished_result(solution, width, height, pixel, lambda);
  result.report = std::move(solution.report);
  result.report.lambda = lambda;
  result.report.radius_px = critical_radius_px(lambda, pixel);
  return result;
}

// The mesh is not symmetric under transposition, so a mask and its transpose would be solved on different meshes
// and could differ in a pixel. Each such pair is solved in one canonical orientation: wider than tall, and for a
// square the one whose bytes compare smaller; the other gets the transposed result.
bool solve_transposed(const cv::Mat& binary) {
  if (binary.rows != binary.cols) return binary.rows > binary.cols;
  // The transpose's bytes against the mask's, in row-major order, without making the transpose: the first
  // position where they differ decides, and it usually comes within the first rows that hold the shape.
  for (int r = 0; r < binary.rows; ++r) {
    const std::uint8_t* row = binary.ptr<std::uint8_t>(r);
    for (int c = 0; c < binary.cols; ++c) {
      const std::uint8_t mirrored = binary.at<std::uint8_t>(c, r);  // the transpose's (r, c)
      if (mirrored != row[c]) return mirrored < row[c];
    }
  }
  return false;  // symmetric: either orientation is the same problem
}

// The result for the transposed image: mask transposed, points (x, y) -> (y, x), each ring reversed so that
// outer rings keep a positive shoelace area and holes a negative one.
Result transposed(Result result) {
  cv::Mat mask;  // into a new matrix: in place (result.mask = result.mask.t(), square) took 4 times as long
  cv::transpose(result.mask, mask);
  result.mask = mask;
  for (Contour& contour : result.contours) {
    for (Point2& p : contour.points) std::swap(p.x, p.y);
    std::reverse(contour.points.begin(), contour.points.end());
  }
  return result;
}

Result smooth_mask(const cv::Mat& mask, const Options& options) {
  if (mask.empty()) throw InvalidInput("mask is empty");
  // Validates the options; the same for the mask and its transpose (it reads max(width, height)).
  double lambda = effective_lambda(options, mask.cols, mask.rows);
  check_pixel_budget(options, mask.cols, mask.rows);
  cv::Mat binary = foreground(mask);  // 255 where foreground
  // An empty or full mask is its own data mask (mirrored borders) and its own transpose: answered in
  // O(pixels), before the data mask's float blur (4 bytes a pixel) and without a mesh.
  const int before = cv::countNonZero(binary);
  if (before == 0 || before == mask.cols * mask.rows) {
    Result result = trivial_result(binary, lambda, before > 0);
    result.report.data_sigma_px = data_sigma_applied(options, 2.0 * std::max(mask.cols, mask.rows) / lambda);
    return result;
  }
  const bool flip = solve_transposed(binary);
  if (flip) {  // into a new matrix: `binary = binary.t()` transposes a square one in place, and binary may be the caller's
    cv::Mat transposed;
    cv::transpose(binary, transposed);
    binary = transposed;
  }
  SmoothReport estimate;  // --radius auto: what the mask says its noise is
  lambda = model_lambda(lambda, options, binary, estimate);
  // The radius as 2 max(w, h) / lambda: the bits data_sigma_applied's clamp at radius / 4 was measured with.
  const double data_sigma = data_sigma_applied(options, 2.0 * std::max(binary.cols, binary.rows) / lambda);
  ModelData data = model_data(binary, data_sigma, lambda, 1.0 / std::max(binary.cols, binary.rows), options);
  binary.release();  // data.mask is what the rest reads (at data sigma 0, binary itself)
  const int foreground = cv::countNonZero(data.mask);
  Result result;
  if (foreground == 0 || foreground == data.mask.cols * data.mask.rows) {
    result = trivial_result(data.mask, lambda, foreground > 0);
  } else {
    const int width = data.mask.cols, height = data.mask.rows;
    const std::vector<Polyline> boundary = mask_boundary(data.mask);
    data.mask.release();  // the solve reads the boundary, not the pixels: 4 MB less at its peak at 2048 px
    result = smooth_normalized(boundary, width, height, lambda, options, data);
  }
  result.report.data_sigma_px = data_sigma;
  record_estimate(estimate, result.report);
  return flip ? transposed(std::move(result)) : result;
}

Result smooth_rings(const std::vector<Ring>& rings, int width, int height, const Options& options) {
  double lambda = effective_lambda(options, width, height);  // validates the options and the size
  check_pixel_budget(options, width, height);  // the raster is width x height (100000^2 threw cv::Exception)
  std::vector<Polyline> curves;
  for (const Ring& ring : rings) {
    if (ring.size() < 3) throw InvalidInput("a closed curve needs at least 3 points, got " + std::to_string(ring.size()));
    Polyline polyline;
    for (const Point2& p : ring) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidInput("curve has a non-finite point");
      polyline.push_back({p.x, p.y});
    }
    curves.push_back(std::move(polyline));
  }
  if (curves.empty()) {
    cv::Mat empty(height, width, CV_8UC1, cv::Scalar(0));
    return trivial_result(empty, lambda, false);
  }
  // Thin parts and the radius estimate are read from the curves' raster, made only when one of them is asked for;
  // the curves themselves are the data, as given.
  SmoothReport estimate;
  ModelData data;
  if (reads_radius(options) || keeps_thin_parts(options)) {
    std::vector<Contour> outline;
    for (const Ring& ring : rings) outline.push_back(Contour{ring, false, -1});
    const cv::Mat raster = rasterize(outline, cv::Size(width, height));
    lambda = model_lambda(lambda, options, raster, estimate);
    data = curve_model_data(raster, lambda, 1.0 / std::max(width, height), options);
  }
  Result result = smooth_normalized(curves, width, height, lambda, options, data);
  record_estimate(estimate, result.report);
  return result;
}

// report.seconds of the whole call, the pixel stages (threshold, radius estimate, thin parts, data blur) too.
template <class Smoothing>
Result timed(const Smoothing& smoothing) {
  const auto start = std::chrono::steady_clock::now();
  Result result = smoothing();
  result.report.seconds = seconds_since(start);
  return result;
}

}  // namespace

Result smooth(const cv::Mat& mask, const Options& options) {
  const ThreadScope threads(options.threads);
  return timed([&] { return smooth_mask(mask, options); });
}

Result smooth_contours(const std::vector<Ring>& rings, int width, int height, const Options& options) {
  const ThreadScope threads(options.threads);
  return timed([&] { return smooth_rings(rings, width, height, options); });
}

}  // namespace curvesmooth
