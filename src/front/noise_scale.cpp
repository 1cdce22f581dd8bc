#include "front/noise_scale.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace curvesmooth {

namespace {

// Median distance of the chain points to their degree-2 Savitzky-Golay fit over +-h samples (closed chains of at
// least 4 h + 4 points). The fit's centre weights: (3 (3h^2 + 3h - 1) - 15 k^2) / ((2h + 3)(2h + 1)(2h - 1)).
double median_fit_distance(const cv::Mat& inside, int h) {
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(inside.clone(), chains, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::vector<double> weight(2 * h + 1);
  const double denominator = (2.0 * h + 3.0) * (2.0 * h + 1.0) * (2.0 * h - 1.0);
  for (int k = -h; k <= h; ++k) weight[k + h] = (3.0 * (3.0 * h * h + 3.0 * h - 1.0) - 15.0 * k * k) / denominator;
  std::vector<double> distance;
  for (const std::vector<cv::Point>& chain : chains) {
    const int n = static_cast<int>(chain.size());
    if (n < 4 * h + 4) continue;
    for (int i = 0; i < n; ++i) {
      double x = 0.0, y = 0.0;
      for (int k = -h; k <= h; ++k) {
        const cv::Point& p = chain[(i + k + n) % n];
        x += weight[k + h] * p.x, y += weight[k + h] * p.y;
      }
      distance.push_back(std::hypot(chain[i].x - x, chain[i].y - y));
    }
  }
  if (distance.empty()) return 0.0;
  std::nth_element(distance.begin(), distance.begin() + distance.size() / 2, distance.end());
  return distance[distance.size() / 2];
}

struct Region {
  double inscribed = 0.0;  // largest distance to the other phase, px
  int area = 0;
};

// The 8-connected regions of `inside` with their inscribed radius and area.
std::vector<Region> regions(const cv::Mat& inside) {
  cv::Mat labels, stats, centroids, distance;
  const int count = cv::connectedComponentsWithStats(inside, labels, stats, centroids, 8, CV_32S);
  cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<Region> found(static_cast<std::size_t>(std::max(count - 1, 0)));
  for (int y = 0; y < labels.rows; ++y) {
    const int* label = labels.ptr<int>(y);
    const float* d = distance.ptr<float>(y);
    for (int x = 0; x < labels.cols; ++x)
      if (label[x] > 0) found[label[x] - 1].inscribed = std::max(found[label[x] - 1].inscribed, double(d[x]));
  }
  for (int k = 1; k < count; ++k) found[k - 1].area = stats.at<int>(k, cv::CC_STAT_AREA);
  return found;
}

// Regions sorted by equivalent radius sqrt(area / pi); the specks are those below the widest gap (a ratio of at least
// settings.speck_gap) when at least settings.min_specks lie below it: noise specks are many and much smaller than
// the objects, whatever the objects' size. Returns how many of the sorted regions are specks.
std::size_t speck_count(std::vector<Region>& all, const NoiseScaleSettings& settings) {
  std::sort(all.begin(), all.end(), [](const Region& a, const Region& b) { return a.area < b.area; });
  std::size_t cut = 0;
  double widest = settings.speck_gap;
  for (std::size_t k = 1; k < all.size(); ++k) {
    const double ratio = std::sqrt(static_cast<double>(all[k].area) / all[k - 1].area);
    if (ratio >= widest && k >= static_cast<std::size_t>(settings.min_specks)) widest = ratio, cut = k;
  }
  return cut;
}

}  // namespace

NoiseScale estimate_noise_scale(const cv::Mat& binary, const NoiseScaleSettings& settings) {
  CV_Assert(binary.type() == CV_8UC1);
  NoiseScale scale;
  cv::Mat inside;
  cv::compare(binary, 0, inside, cv::CMP_NE);
  const double fit = median_fit_distance(inside, settings.fit_half_window);
  const double floor = settings.digitization_px;
  scale.boundary_px = fit > floor ? std::sqrt(fit * fit - floor * floor) : 0.0;
  // Components and holes alike (TV-L1 treats them alike), less the background that holds the objects.
  std::vector<Region> all = regions(inside), holes = regions(~inside);
  if (!holes.empty()) {
    std::sort(holes.begin(), holes.end(), [](const Region& a, const Region& b) { return a.area < b.area; });
    holes.pop_back();  // the largest background region: what surrounds the objects, not a hole
  }
  all.insert(all.end(), holes.begin(), holes.end());
  const std::size_t specks = speck_count(all, settings);
  for (std::size_t k = 0; k < specks; ++k) scale.speck_px = std::max(scale.speck_px, all[k].inscribed);
  const double wanted = std::max(settings.boundary_factor * scale.boundary_px, settings.speck_factor * scale.speck_px);
  scale.radius_px = std::clamp(wanted, settings.min_radius_px, settings.max_radius_px);
  return scale;
}

}  // namespace curvesmooth
