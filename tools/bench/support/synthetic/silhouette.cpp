#include "synthetic/silhouette.hpp"

#include <curvesmooth/errors.hpp>

#include "front/mask_boundary.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth::synthetic {

namespace {

// Points every `spacing` (or closer) along a closed ring.
Polyline resample(const Polyline& ring, double spacing) {
  Polyline out;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
    const int pieces = std::max(1, static_cast<int>(std::ceil(distance(a, b) / spacing)));
    for (int s = 0; s < pieces; ++s) out.push_back(a + (static_cast<double>(s) / pieces) * (b - a));
  }
  return out;
}

Polyline gaussian_along(const Polyline& ring, double sigma_samples) {
  const int n = static_cast<int>(ring.size());
  const int half = std::min(n / 2, static_cast<int>(std::ceil(3 * sigma_samples)));
  Polyline out(ring.size());
  for (int k = 0; k < n; ++k) {
    Vec2 sum{0, 0};
    double weight = 0;
    for (int j = -half; j <= half; ++j) {
      const double w = std::exp(-0.5 * j * j / (sigma_samples * sigma_samples));
      sum = sum + w * ring[((k + j) % n + n) % n];
      weight += w;
    }
    out[k] = sum / weight;
  }
  return out;
}

}  // namespace

std::vector<Polyline> silhouette_outline(const cv::Mat& mask, double frame_px, double fill) {
  if (mask.empty() || mask.type() != CV_8UC1) throw InvalidInput("silhouette_outline: mask must be non-empty CV_8UC1");
  constexpr double kSpacing = 0.5, kSigma = 1.0;  // source px
  std::vector<Polyline> rings;
  for (const Polyline& ring : mask_boundary(mask)) rings.push_back(gaussian_along(resample(ring, kSpacing), kSigma / kSpacing));
  const double scale = fill * frame_px / std::max(mask.cols, mask.rows);
  const Vec2 offset{0.5 * (frame_px - scale * mask.cols), 0.5 * (frame_px - scale * mask.rows)};
  for (Polyline& ring : rings)
    for (Vec2& p : ring) p = offset + scale * p;
  return rings;
}

}  // namespace curvesmooth::synthetic
