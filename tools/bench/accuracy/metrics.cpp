#include "bench/accuracy/metrics.hpp"

#include "baselines/curve_distance.hpp"
#include "front/mask_boundary.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace curvesmooth::bench {

namespace {

double percentile95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(0.95 * (v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

SegmentDistance segments_of(const std::vector<Polyline>& curves) {
  std::vector<Vec2> a, b;
  for (const Polyline& ring : curves)
    for (std::size_t k = 0; k < ring.size(); ++k) a.push_back(ring[k]), b.push_back(ring[(k + 1) % ring.size()]);
  return SegmentDistance(a, b);
}

double directed_p95(const std::vector<Polyline>& from, const SegmentDistance& to) {
  std::vector<double> d;
  for (const Vec2& p : baselines::sample_curves(from, 0.25)) d.push_back(to(p));
  return percentile95(std::move(d));
}

// Points at equal arc-length steps of about `spacing` along a closed ring (vertices are not kept, so the
// steps are equal whatever the ring's vertex density).
Polyline uniform_resample(const Polyline& ring, double spacing) {
  const std::size_t n = ring.size();
  double length = 0.0;
  for (std::size_t k = 0; k < n; ++k) length += distance(ring[k], ring[(k + 1) % n]);
  const int count = static_cast<int>(std::lround(length / spacing));
  Polyline out;
  if (count < 3) return out;
  const double step = length / count;
  std::size_t k = 0;
  double at = 0.0;  // arc length at ring[k]
  for (int j = 0; j < count; ++j) {
    const double s = j * step;
    while (at + distance(ring[k], ring[(k + 1) % n]) < s && k + 1 < n) at += distance(ring[k], ring[(k + 1) % n]), ++k;
    const Vec2 a = ring[k], b = ring[(k + 1) % n];
    const double l = distance(a, b);
    out.push_back(l > 0 ? a + ((s - at) / l) * (b - a) : a);
  }
  return out;
}

// Sum of |turning angle| of closed rings, resampled every 1 px of arc and smoothed with a Gaussian of sigma
// 2 px, which removes the 45-degree staircase of pixel edges.
double total_turning(const std::vector<Polyline>& curves) {
  constexpr double kSigma = 2.0;
  double total = 0.0;
  for (const Polyline& ring : curves) {
    const Polyline p = uniform_resample(ring, 1.0);
    const int n = static_cast<int>(p.size());
    if (n < 3) continue;
    const int half = std::min(n / 2, static_cast<int>(3 * kSigma));
    std::vector<double> w;
    for (int j = -half; j <= half; ++j) w.push_back(std::exp(-0.5 * j * j / (kSigma * kSigma)));
    Polyline q(n);
    for (int k = 0; k < n; ++k) {
      Vec2 sum{0, 0};
      double wsum = 0;
      for (int j = -half; j <= half; ++j) {
        const double wj = w[j + half];
        sum = sum + wj * p[((k + j) % n + n) % n];
        wsum += wj;
      }
      q[k] = sum / wsum;
    }
    for (int k = 0; k < n; ++k) {
      const Vec2 a = q[k] - q[(k + n - 1) % n], b = q[(k + 1) % n] - q[k];
      if (norm(a) < 1e-12 || norm(b) < 1e-12) continue;
      total += std::abs(std::atan2(cross(a, b), dot(a, b)));
    }
  }
  return total;
}

// Foreground components (8-connected) and holes (4-connected background not touching the border).
std::pair<int, int> topology(const cv::Mat& mask) {
  cv::Mat fg = mask != 0, labels;
  const int foreground = cv::connectedComponents(fg, labels, 8) - 1;
  cv::Mat bg = mask == 0, padded;
  cv::copyMakeBorder(bg, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  const int holes = cv::connectedComponents(padded, labels, 4) - 2;  // minus the label 0 and the outer background
  return {foreground, holes};
}

}  // namespace

cv::Mat rasterize_px(const std::vector<Polyline>& curves_px, int size) {
  const EvenOddRule rule(curves_px);
  cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c)
      if (rule.inside({c + 0.5, r + 0.5})) mask.at<std::uint8_t>(r, c) = 255;
  return mask;
}

Reference make_reference(const std::vector<Polyline>& clean, const cv::Mat& clean_mask) {
  return {clean, segments_of(clean), total_turning(mask_boundary(clean_mask)), topology(clean_mask)};
}

Score score_curves(const std::vector<Polyline>& curves, const cv::Mat& mask, const Reference& ref) {
  Score s;
  if (curves.empty()) {
    s.mean = s.p95 = kMissingPx;
  } else {
    s.mean = std::min(kMissingPx, baselines::curve_distance(curves, ref.clean, 0.25).mean);
    s.p95 = std::min(kMissingPx, std::max(directed_p95(curves, ref.clean_distance),
                                          directed_p95(ref.clean, segments_of(curves))));
  }
  s.turning = total_turning(curves) / ref.clean_turning;
  const auto t = topology(mask);
  s.components_wrong = std::abs(t.first - ref.clean_topology.first) + std::abs(t.second - ref.clean_topology.second);
  return s;
}

Score score_mask(const cv::Mat& mask, const Reference& ref) { return score_curves(mask_boundary(mask), mask, ref); }

}  // namespace curvesmooth::bench
