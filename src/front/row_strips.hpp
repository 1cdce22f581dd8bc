#pragma once
// Whole-image pixel passes by strips of rows on the team (issue 15). OpenCV's element-wise functions (compare,
// subtract, bitwise_not, copyTo) run on the calling thread; on a large image each is one thread's stream through
// memory while the others wait. By strips, each thread streams its own rows and writes the values the whole
// image's call writes (element-wise: a pixel's value depends on that pixel alone).
#include "first_exception.hpp"

#include <opencv2/core.hpp>

#include <algorithm>

#include <omp.h>

namespace curvesmooth {

/// Calls pass(y0, y1) on strips of rows (of some 2^16 pixels, `cols` a row) that cover [0, rows) exactly once: on
/// the team when the image has at least 2^20 pixels and no parallel region encloses the call (a team's start costs
/// more than a smaller image's rows), else once, for all the rows, on the calling thread. The pass writes its own
/// rows only.
template <class Pass>
void for_row_strips(int rows, long cols, Pass&& pass) {
  constexpr long kTeamPixels = 1L << 20, kStripPixels = 1L << 16;
  if (rows * cols < kTeamPixels || omp_in_parallel() || omp_get_max_threads() == 1) {
    pass(0, rows);
    return;
  }
  const int strip_rows = static_cast<int>(std::max(1L, kStripPixels / std::max(1L, cols)));
  const int strips = (rows + strip_rows - 1) / strip_rows;
  FirstException failure;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < strips; ++k) failure.run([&] { pass(k * strip_rows, std::min(rows, (k + 1) * strip_rows)); });
  failure.rethrow();
}

/// A new image of `size` and `type` whose rows [y0, y1) op(y0, y1, strip) writes into `strip` (those rows of it),
/// by strips. The strip is a const header: an OpenCV function given it as its output writes into it, and one that
/// would make an output of another size or type throws instead of filling a buffer of its own.
template <class Op>
cv::Mat made_by_strips(cv::Size size, int type, Op&& op) {
  cv::Mat out(size, type);
  for_row_strips(size.height, size.width, [&](int y0, int y1) {
    const cv::Mat strip = out.rowRange(y0, y1);
    op(y0, y1, strip);
  });
  return out;
}

/// 255 where `image` (single-channel) is not 0, else 0: cv::compare(image, 0, out, cv::CMP_NE), by strips.
inline cv::Mat non_zero_mask(const cv::Mat& image) {
  return made_by_strips(image.size(), CV_8UC1,
                        [&](int y0, int y1, const cv::Mat& strip) { cv::compare(image.rowRange(y0, y1), 0, strip, cv::CMP_NE); });
}

/// A copy of `image`, by strips.
inline cv::Mat copy_of(const cv::Mat& image) {
  return made_by_strips(image.size(), image.type(),
                        [&](int y0, int y1, const cv::Mat& strip) { image.rowRange(y0, y1).copyTo(strip); });
}

}  // namespace curvesmooth
