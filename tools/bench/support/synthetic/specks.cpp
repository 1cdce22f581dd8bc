#include "synthetic/specks.hpp"

#include "baselines/curve_distance.hpp"
#include "synthetic/boundary_noise.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace curvesmooth::synthetic {

namespace {

bool inside(const cv::Mat& clean, Vec2 p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  return x >= 0 && y >= 0 && x < clean.cols && y < clean.rows && clean.at<std::uint8_t>(y, x) != 0;
}

}  // namespace

void add_specks(cv::Mat& mask, const cv::Mat& clean, const std::vector<Polyline>& clean_rings,
                const SpeckSettings& settings, std::mt19937& random) {
  const int size = mask.cols;
  std::uniform_real_distribution<double> where(4, size - 4), radius(settings.radius_min, settings.radius_max);
  std::uniform_real_distribution<double> unit(0.0, 1.0), turn(0.0, 2 * M_PI);
  std::vector<Vec2> boundary, normal;  // samples of the clean outline every 1 px, for bumps and bites
  if (settings.touching > 0) {
    for (const Polyline& ring : clean_rings) {
      const Polyline samples = baselines::sample_curves({ring}, 1.0);
      const std::vector<Vec2> n = ring_normals(samples);
      boundary.insert(boundary.end(), samples.begin(), samples.end());
      normal.insert(normal.end(), n.begin(), n.end());
    }
  }
  auto draw = [&](Vec2 centre, bool speck) {
    // Draws the cluster from its first disk's centre; further disks start at the previous one's rim.
    const int disks = settings.cluster_max > 1 ? 1 + static_cast<int>(unit(random) * settings.cluster_max) % settings.cluster_max : 1;
    Vec2 at = centre;
    for (int d = 0; d < disks; ++d) {
      const double r = radius(random);
      if (d > 0) {
        const double a = turn(random);
        at = at + r * Vec2{std::cos(a), std::sin(a)};
      }
      cv::circle(mask, {static_cast<int>(at.x), static_cast<int>(at.y)}, static_cast<int>(std::lround(r)),
                 cv::Scalar(speck ? 255 : 0), cv::FILLED, cv::LINE_8);
    }
  };
  for (int placed = 0, want = settings.specks + settings.pinholes; placed < want;) {
    const bool speck = placed < settings.specks;
    if (!boundary.empty() && unit(random) < settings.touching) {
      // A bump (speck) or a bite (pinhole): centred off the clean boundary by less than a disk radius.
      const std::size_t k = static_cast<std::size_t>(unit(random) * boundary.size()) % boundary.size();
      Vec2 out = normal[k];
      if (inside(clean, boundary[k] + 2.0 * out)) out = -1.0 * out;
      const double offset = settings.radius_min * (0.2 + 0.6 * unit(random));
      draw(boundary[k] + (speck ? offset : -offset) * out, speck);
      ++placed;
      continue;
    }
    const int x = static_cast<int>(where(random)), y = static_cast<int>(where(random));
    if ((clean.at<std::uint8_t>(y, x) != 0) == speck) continue;
    draw({static_cast<double>(x), static_cast<double>(y)}, speck);
    ++placed;
  }
}

}  // namespace curvesmooth::synthetic
