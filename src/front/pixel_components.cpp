#include "front/pixel_components.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>

namespace curvesmooth {

PixelComponents pixel_components(const cv::Mat& image, int connectivity) {
  CV_Assert(image.type() == CV_8UC1 && (connectivity == 4 || connectivity == 8));
  PixelComponents found;
  const int count = cv::connectedComponents(image, found.labels, connectivity, CV_32S);
  // Per label: the box's corners (left, top, right, bottom, inclusive) while the rows are read.
  struct Extent {
    int left = INT_MAX, top = INT_MAX, right = INT_MIN, bottom = INT_MIN;
    long area = 0;
  };
  std::vector<Extent> extent(static_cast<std::size_t>(count));
  for (int y = 0; y < found.labels.rows; ++y) {
    const int* row = found.labels.ptr<int>(y);
    const int cols = found.labels.cols;
    for (int x = 0; x < cols;) {
      const int label = row[x], start = x++;
      // The run's end, eight labels at a time while all eight are its own (a branch-free test the compiler
      // vectorizes: runs of the background are most of a mask's pixels), then one at a time.
      for (; x + 8 <= cols; x += 8) {
        int differs = 0;
        for (int k = 0; k < 8; ++k) differs |= row[x + k] ^ label;
        if (differs != 0) break;
      }
      while (x < cols && row[x] == label) ++x;
      Extent& e = extent[label];
      e.left = std::min(e.left, start), e.right = std::max(e.right, x - 1);
      e.top = std::min(e.top, y), e.bottom = y;
      e.area += x - start;
    }
  }
  found.components.resize(static_cast<std::size_t>(count));
  for (int label = 0; label < count; ++label) {
    const Extent& e = extent[label];
    PixelComponent& component = found.components[label];
    component.area = static_cast<int>(e.area);
    // A label with no pixel (label 0 of an image with no zero pixel) gets an empty box at the origin.
    if (e.area > 0) component.box = cv::Rect(e.left, e.top, e.right - e.left + 1, e.bottom - e.top + 1);
  }
  return found;
}

}  // namespace curvesmooth
