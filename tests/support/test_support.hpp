#pragma once
// Small helpers the unit tests share: mask comparison, a pixel-exact disk, text files, scratch folders, CPU time.
#include <opencv2/core.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace curvesmooth::test {

/// Pixels where one mask is foreground (non-zero) and the other is not.
inline int mismatches(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat differ;
  cv::compare(a != 0, b != 0, differ, cv::CMP_NE);
  return cv::countNonZero(differ);
}

/// 255 at the pixels whose centre is within r of `centre` (pixel coordinates, pixel (x, y) centred at x + 0.5).
inline cv::Mat disk_mask(cv::Size size, cv::Point2d centre, double r) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      if (std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y) < r) mask.at<unsigned char>(y, x) = 255;
  return mask;
}

/// CPU seconds (user and system) of getrusage's `who`: RUSAGE_SELF, every thread of this process; RUSAGE_CHILDREN,
/// the children that ended so far.
inline double cpu_seconds(int who) {
  rusage usage{};
  getrusage(who, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// An empty folder under the temporary directory, named after the test and the process.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("curvesmooth_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace curvesmooth::test
