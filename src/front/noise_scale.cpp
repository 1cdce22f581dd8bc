#include "front/noise_scale.hpp"

#include "first_exception.hpp"
#include "front/inscribed_radius.hpp"
#include "front/pixel_components.hpp"
#include "front/row_strips.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace curvesmooth {

namespace {

// A region's box of fewer pixels is not worth a team for its one transform.
constexpr long kTeamPixels = 1L << 16;

// Median distance of the chain points to their degree-2 Savitzky-Golay fit over +-h samples (closed chains of at
// least 4 h + 4 points). The fit's centre weights: (3 (3h^2 + 3h - 1) - 15 k^2) / ((2h + 3)(2h + 1)(2h - 1)).
double median_fit_distance(const cv::Mat& inside, int h) {
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(inside, chains, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);  // leaves its input as it is (OpenCV >= 3.2)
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
  double inscribed = 0.0;  // largest distance to the other phase, px (for a region too large to be a speck, maybe
                           // only a value with the same is_compact: see compactness_without_transform)
  int area = 0;
};

// A region is compact, a speck's shape, when its area is at most compact_fill disks of its inscribed radius (a
// disk: 1; three disks in a row: 3); longer regions (a band of 4 widths: 5) are pieces of objects, such as twigs
// that noise cut off, and thin parts keep or remove them (front/thin_parts.hpp), not the radius.
bool is_compact(const Region& region, const NoiseScaleSettings& settings) {
  return region.area <= settings.compact_fill * M_PI * region.inscribed * region.inscribed;
}

// The inscribed radius as regions() records it: the square root of an integer squared distance, rounded to float
// as cv::distanceTransform's.
double inscribed_from_squared(long squared) { return squared >= 0 ? double(float(std::sqrt(double(squared)))) : 0.0; }

// The largest area whose inscribed radius largest_speck reads for more than is_compact: a region below the gap
// counts only within speck_gap of the median size, sqrt(area / pi) + 1/2, which is at most speck_median_px + 1/2.
double speck_area_bound(const NoiseScaleSettings& settings) {
  const double radius = settings.speck_gap * (settings.speck_median_px + 0.5) - 0.5;
  return M_PI * radius * radius;
}

// For a region larger than speck_area_bound, only is_compact reads its inscribed radius, and a bound can decide it
// without the transform over its box (at 4096 px the scene's four shapes took 57 ms of it): with S the least squared
// distance at which is_compact holds, a pixel of the region with no zero pixel of `inside` at a squared distance below
// S proves it compact (the middle of the longest run of the box's middle row: a blob's centre), and cells bounding
// every pixel's distance below sqrt(S) prove it not (pinholes in a large shape). Returns an inscribed radius with
// is_compact's answer (sqrt S, or the one below it), or -1 when neither proves it and the transform decides.
double compactness_without_transform(const cv::Mat& inside, const RunComponents& parts, const ComponentRuns& grouped,
                                     int c, const cv::Rect& box, const NoiseScaleSettings& settings) {
  Region region;
  region.area = static_cast<int>(grouped.area[c]);
  if (static_cast<long>(region.area) == static_cast<long>(inside.total())) return -1.0;  // no zero pixel: radius 0
  long squared = std::max(1L, static_cast<long>(region.area / (settings.compact_fill * M_PI)));
  for (region.inscribed = inscribed_from_squared(squared); !is_compact(region, settings);
       region.inscribed = inscribed_from_squared(++squared)) {
  }
  while (squared > 1) {  // the least: is_compact fails one below
    Region below = region;
    below.inscribed = inscribed_from_squared(squared - 1);
    if (!is_compact(below, settings)) break;
    region = below, --squared;
  }
  const cv::Rect& own = grouped.box[c];
  const int middle = own.y + own.height / 2;
  const RunComponents::Run* widest = nullptr;
  for (int e = grouped.begin[c]; e < grouped.begin[c + 1]; ++e) {
    const RunComponents::Run& run = parts.runs[grouped.order[e]];
    if (run.y == middle && (!widest || run.x1 - run.x0 > widest->x1 - widest->x0)) widest = &run;
  }
  if (widest && no_zero_within(inside, cv::Point((widest->x0 + widest->x1 - 1) / 2, middle), squared))
    return region.inscribed;
  if (largest_squared_distance_below(inside(box), grouped.mask(parts, c, box), squared))
    return inscribed_from_squared(squared - 1);
  return -1.0;
}

// The 8-connected regions of `inside` with their inscribed radius and area, in the order of their first pixels; with
// `drop_largest`, the largest region (the background around the objects; of equal ones the first) is left out, and
// its inscribed radius is not measured. As runs, with no label image.
std::vector<Region> regions(const cv::Mat& inside, bool drop_largest, const NoiseScaleSettings& settings) {
  const RunComponents parts = run_components(inside, 8);
  const ComponentRuns grouped = component_runs(parts);
  const int count = parts.count;
  std::vector<Region> found(static_cast<std::size_t>(count));
  for (int c = 0; c < count; ++c) found[c].area = static_cast<int>(grouped.area[c]);
  if (found.empty()) return found;
  const auto by_area = [](const Region& a, const Region& b) { return a.area < b.area; };
  const int skipped =
      drop_largest ? static_cast<int>(std::max_element(found.begin(), found.end(), by_area) - found.begin()) : -1;
  // Each region's inscribed radius on its box grown by one pixel: the nearest pixel of the other phase to any of
  // its pixels is next to the region (the segment to it runs inside the region), so inside that box. When the
  // boxes add up to more than the image (nested rings), one distance transform of the whole image instead.
  const cv::Rect image(0, 0, inside.cols, inside.rows);
  std::vector<cv::Rect> boxes(found.size());
  long covered = 0;
  const double speck_area = speck_area_bound(settings);
  std::vector<std::uint8_t> proven(static_cast<std::size_t>(count), 0);  // decided by a bound: no transform
  for (int c = 0; c < count; ++c) {
    if (c == skipped) continue;
    const cv::Rect& box = grouped.box[c];
    boxes[c] = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) & image;
    if (found[c].area > speck_area) {
      const double inscribed = compactness_without_transform(inside, parts, grouped, c, boxes[c], settings);
      if (inscribed >= 0.0) {
        found[c].inscribed = inscribed, proven[c] = 1;
        continue;
      }
    }
    covered += boxes[c].area();
  }
  if (covered > image.area()) {
    cv::Mat distance;
    cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    for (std::size_t k = 0; k < parts.runs.size(); ++k) {
      if (proven[parts.component[k]]) continue;
      const RunComponents::Run& run = parts.runs[k];
      const float* d = distance.ptr<float>(run.y);
      double& inscribed = found[parts.component[k]].inscribed;
      for (int x = run.x0; x < run.x1; ++x) inscribed = std::max(inscribed, double(d[x]));
    }
  } else {
    // Each region's mask on its box. Exact squared distances in integers, rounded to float as
    // cv::distanceTransform's (the same values; about 3 times faster on the large boxes). Regions on all threads.
    // A region whose box is more than a thread's share of them all (one large shape) would keep one thread busy
    // while the others wait: those go first, each on the whole team.
    const int team = omp_get_max_threads();
    const auto measure = [&](int c, int threads) {
      const long squared = largest_squared_distance(inside(boxes[c]), grouped.mask(parts, c, boxes[c]), threads);
      found[c].inscribed = inscribed_from_squared(squared);
    };
    const auto large = [&](int c) {
      return team > 1 && boxes[c].area() >= kTeamPixels && boxes[c].area() > covered / (2L * team);
    };
    for (int c = 0; c < count; ++c)
      if (c != skipped && !proven[c] && large(c)) measure(c, team);
    FirstException failure;
#pragma omp parallel for schedule(dynamic, 16)
    for (int c = 0; c < count; ++c)
      failure.run([&] {
        if (c != skipped && !proven[c] && !large(c)) measure(c, 1);
      });
    failure.rethrow();
  }
  if (skipped >= 0) found.erase(found.begin() + skipped);
  return found;
}

// The specks: compact regions far smaller than the rest. Sorted by size, the equivalent radius sqrt(area / pi)
// plus half a pixel (what digitization adds to or takes from a radius: the tiny specks' 1, 5 and 13 pixels are
// not sizes three times apart), they are those below the widest gap when at least settings.min_specks lie below
// it (a ratio of at least speck_gap): noise specks are many and much smaller than the objects, whatever the
// objects' size. The list is the compact regions and, when it is long, the largest region (one shape whose twigs
// noise cut into pieces of every size, which are not in the list). Returns the specks' largest inscribed radius,
// 0 with none.
double largest_speck(const std::vector<Region>& all, const NoiseScaleSettings& settings) {
  if (all.empty()) return 0.0;
  const auto by_area = [](const Region& a, const Region& b) { return a.area < b.area; };
  std::vector<Region> sorted;
  for (const Region& region : all)
    if (is_compact(region, settings)) sorted.push_back(region);
  std::sort(sorted.begin(), sorted.end(), by_area);
  // The largest region, when it is not compact (of several of the largest area, one that is not: the list does not
  // depend on the regions' order).
  const int largest_area = std::max_element(all.begin(), all.end(), by_area)->area;
  const auto largest = std::find_if(all.begin(), all.end(), [&](const Region& region) {
    return region.area == largest_area && !is_compact(region, settings);
  });
  if (largest != all.end()) sorted.push_back(*largest);
  const auto equivalent_radius = [](const Region& region) { return std::sqrt(region.area / M_PI); };
  // Gap ratios compare sizes with half a pixel added, so that 1- and 2-pixel specks are not a gap of 1.4.
  const auto size = [&](const Region& region) { return equivalent_radius(region) + 0.5; };
  std::size_t cut = 0;
  double widest = 0.0;
  for (std::size_t k = std::max<std::size_t>(1, settings.min_specks); k < sorted.size(); ++k) {
    const double ratio = size(sorted[k]) / size(sorted[k - 1]);
    if (ratio >= settings.speck_gap && ratio > widest) widest = ratio, cut = k;
  }
  if (cut == 0) return 0.0;
  // Noise specks are mostly a few pixels across; below a gap, regions whose median is larger are objects (dots,
  // nuclei: holes in a thresholded tissue), whatever lies above the gap.
  if (equivalent_radius(sorted[cut / 2]) > settings.speck_median_px) return 0.0;
  const double median = size(sorted[cut / 2]);
  // The specks' radius is that of the noise population: regions within the gap ratio of its median. Larger ones
  // below the gap are objects among the noise (nuclei in a thresholded image), not specks.
  double speck = 0.0;
  for (std::size_t k = 0; k < cut && size(sorted[k]) <= settings.speck_gap * median; ++k)
    speck = std::max(speck, sorted[k].inscribed);
  return speck;
}

}  // namespace

NoiseScale estimate_noise_scale(const cv::Mat& binary, const NoiseScaleSettings& settings) {
  CV_Assert(binary.type() == CV_8UC1);
  NoiseScale scale;
  const cv::Mat inside = non_zero_mask(binary);
  const double fit = median_fit_distance(inside, settings.fit_half_window);
  const double floor = settings.digitization_px;
  scale.boundary_px = fit > floor ? std::sqrt(fit * fit - floor * floor) : 0.0;
  // Components and holes alike (TV-L1 treats them alike), less the background that holds the objects.
  // The largest background region is what surrounds the objects, not a hole.
  const cv::Mat outside = made_by_strips(inside.size(), CV_8UC1, [&](int y0, int y1, const cv::Mat& strip) {
    cv::bitwise_not(inside.rowRange(y0, y1), strip);
  });
  std::vector<Region> all = regions(inside, false, settings), holes = regions(outside, true, settings);
  std::sort(holes.begin(), holes.end(), [](const Region& a, const Region& b) { return a.area < b.area; });
  all.insert(all.end(), holes.begin(), holes.end());
  scale.speck_px = largest_speck(all, settings);
  const double wanted = std::max(settings.boundary_factor * scale.boundary_px, settings.speck_factor * scale.speck_px);
  scale.radius_px = std::clamp(wanted, settings.min_radius_px, settings.max_radius_px);
  return scale;
}

}  // namespace curvesmooth
