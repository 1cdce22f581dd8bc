// Label images (issue 7): time of smooth_labels against the total boundary length.
// A synthetic 16-bit image holds N noisy disks of the same size on a grid (pairs of them touching),
// N = 250, 500, 1000 in the same image, and 250 in an image of 4 times the area: if the cost follows the
// boundary, seconds / boundary stays flat across rows and the larger image costs no more.
//   bench_labels [repeats=1]
#include <curvesmooth/labels.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

// N labels, ids 1..N, in cells of 40 px; the disks of a horizontal pair overlap, so they touch.
cv::Mat noisy_disks(int count, int side, unsigned seed) {
  cv::Mat labels(side, side, CV_16UC1, cv::Scalar(0));
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.8, 0.8), phase(0.0, 6.283);
  const int cell = 40, per_row = side / cell;
  for (int n = 0; n < count; ++n) {
    const int cx = (n % per_row) * cell + cell / 2 + (n % 2 == 0 ? 6 : -6), cy = (n / per_row) * cell + cell / 2;
    const double shift = phase(random);
    for (int r = cy - 20; r < cy + 20; ++r)
      for (int c = cx - 20; c < cx + 20; ++c) {
        if (r < 0 || c < 0 || r >= side || c >= side) continue;
        const double dx = c + 0.5 - cx, dy = r + 0.5 - cy;
        const double radius = 14.0 + 1.5 * std::sin(7.0 * std::atan2(dy, dx) + shift) + jitter(random);
        if (std::hypot(dx, dy) < radius) labels.at<unsigned short>(r, c) = static_cast<unsigned short>(n + 1);
      }
  }
  return labels;
}

// Total boundary length in pixels: the pixel edges between different values (the image side counts).
long boundary_length(const cv::Mat& labels) {
  long length = 0;
  for (int r = 0; r < labels.rows; ++r)
    for (int c = 0; c < labels.cols; ++c) {
      const int v = labels.at<unsigned short>(r, c);
      const int right = c + 1 < labels.cols ? labels.at<unsigned short>(r, c + 1) : 0;
      const int below = r + 1 < labels.rows ? labels.at<unsigned short>(r + 1, c) : 0;
      length += (v != right) + (v != below);
      if (c == 0) length += v != 0;
      if (r == 0) length += v != 0;
    }
  return length;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
  struct Case {
    int labels, side;
  };
  const Case cases[] = {{250, 1280}, {500, 1280}, {1000, 1280}, {250, 2560}};
  std::printf("%8s %10s %12s %10s %10s %14s %12s\n", "labels", "image", "boundary_px", "survivors", "seconds",
              "us_per_bnd_px", "vertices");
  for (const Case& c : cases) {
    const cv::Mat input = noisy_disks(c.labels, c.side, 2009);
    const long boundary = boundary_length(input);
    std::vector<double> times;
    curvesmooth::LabelResult result;
    for (int k = 0; k < repeats; ++k) {
      const auto start = std::chrono::steady_clock::now();
      result = curvesmooth::smooth_labels(input, curvesmooth::Options{});
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    const double median = times[times.size() / 2];
    int survivors = 0;
    long vertices = 0;
    for (const curvesmooth::LabelStats& s : result.per_label) {
      survivors += s.output_pixels > 0;
      vertices += s.report.vertices;
    }
    std::printf("%8d %5dx%-4d %12ld %10d %10.2f %14.1f %12ld\n", c.labels, c.side, c.side, boundary, survivors, median,
                1e6 * median / boundary, vertices);
  }
  return 0;
}
