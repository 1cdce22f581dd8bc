#include "front/inscribed_radius.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <omp.h>

namespace curvesmooth {

namespace {

// The largest (or with `smallest`, the smallest) of the squared distances at the region's pixels; -1 when there is
// none. The columns, then the rows, are independent: `threads` share them (the same integers for any team).
long extreme_squared_distance(const cv::Mat& inside, const cv::Mat& region, bool smallest, int threads) {
  CV_Assert(inside.type() == CV_8UC1 && region.type() == CV_8UC1 && inside.size() == region.size());
  const int w = inside.cols, h = inside.rows;
  // g = the distance along the column to its nearest zero pixel, `far` (beyond any distance in the image) when the
  // column has none.
  const int far = w + h + 1;
  thread_local std::vector<int> g;  // the caller's, shared by its team
  g.resize(static_cast<std::size_t>(w) * h);
  int* const values = g.data();
  // The column pass over the columns [x0, x1), walked row by row; true when one of them holds a zero pixel.
  const auto column_pass = [&](int x0, int x1) {
    bool any_zero = false;
    for (int y = 0; y < h; ++y) {
      const unsigned char* in = inside.ptr<unsigned char>(y);
      int* here = values + static_cast<std::size_t>(y) * w;
      const int* above = y > 0 ? here - w : nullptr;
      for (int x = x0; x < x1; ++x) {
        here[x] = in[x] == 0 ? 0 : above ? std::min(far, above[x] + 1) : far;
        any_zero = any_zero || in[x] == 0;
      }
    }
    for (int y = h - 2; y >= 0; --y) {
      int* here = values + static_cast<std::size_t>(y) * w;
      const int* below = here + w;
      for (int x = x0; x < x1; ++x) here[x] = std::min(here[x], below[x] + 1);
    }
    return any_zero;
  };
  bool any_zero = false;
  if (threads > 1) {  // strips of columns (one thread's: no parallel region, which costs a call per region)
    const int strips = std::min(w, 4 * threads);
#pragma omp parallel for num_threads(threads) schedule(static) reduction(|| : any_zero)
    for (int strip = 0; strip < strips; ++strip)
      any_zero = column_pass(static_cast<int>(static_cast<long>(w) * strip / strips),
                             static_cast<int>(static_cast<long>(w) * (strip + 1) / strips)) ||
                 any_zero;
  } else {
    any_zero = column_pass(0, w);
  }
  if (!any_zero) return -1;
  // Row pass: the lower envelope of the parabolas (x - u)^2 + g(u)^2 over the columns u, read at the region's
  // pixels only. The intersections are floors of quotients of integers below 2^31 by at most 2^15 when the sides are
  // below 2^14: in doubles the quotient is then within 2^-22 of the true one, never across an integer from it (at
  // least 2^-15 away, or on one). Longer sides (a strip) take the integer division.
  const bool in_doubles = w < (1 << 14) && h < (1 << 14);
  const auto better = [smallest](long value, long than) {
    return than < 0 || (value >= 0 && (smallest ? value < than : value > than));
  };
  // Row y's extreme into `extreme`, with the envelope's sites and starts in the scratch given.
  const auto row_pass = [&](int y, std::vector<int>& site, std::vector<int>& start, long& extreme) {
    const unsigned char* in_region = region.ptr<unsigned char>(y);
    if (std::all_of(in_region, in_region + w, [](unsigned char v) { return v == 0; })) return;
    const int* gy = values + static_cast<std::size_t>(y) * w;
    const auto f = [&](long x, int u) { return (x - u) * (x - u) + static_cast<long>(gy[u]) * gy[u]; };
    const auto separation = [&](int i, int u) {  // the last x at which i's parabola is below u's
      if (in_doubles) {
        const double numerator = double(u) * u - double(i) * i + double(gy[u]) * gy[u] - double(gy[i]) * gy[i];
        return static_cast<long>(std::floor(numerator / (2.0 * (u - i))));
      }
      const long numerator = static_cast<long>(u) * u - static_cast<long>(i) * i + static_cast<long>(gy[u]) * gy[u] -
                             static_cast<long>(gy[i]) * gy[i];
      const long denominator = 2L * (u - i);  // > 0
      return numerator / denominator - (numerator % denominator < 0);
    };
    int q = 0;
    site[0] = 0;
    start[0] = 0;
    for (int u = 1; u < w; ++u) {
      while (q >= 0 && f(start[q], site[q]) > f(start[q], u)) --q;
      if (q < 0) {
        q = 0;
        site[0] = u;
      } else {
        const long next = 1 + separation(site[q], u);
        if (next < w) {
          ++q;
          site[q] = u;
          start[q] = static_cast<int>(next);
        }
      }
    }
    for (int x = w - 1; x >= 0; --x) {
      if (in_region[x] != 0) {
        const long value = f(x, site[q]);
        if (better(value, extreme)) extreme = value;
      }
      if (x == start[q]) --q;
    }
  };
  long extreme = -1;
  if (threads > 1) {
    // Each member's scratch, made before the region (an allocation that failed inside it would terminate).
    std::vector<std::vector<int>> site(threads, std::vector<int>(w)), start(threads, std::vector<int>(w));
#pragma omp parallel num_threads(threads)
    {
      const int member = omp_get_thread_num();
      long own = -1;  // this member's rows' extreme
#pragma omp for schedule(dynamic, 16)  // the region's rows may lie in one part of the box
      for (int y = 0; y < h; ++y) row_pass(y, site[member], start[member], own);
#pragma omp critical(curvesmooth_extreme_squared_distance)
      if (better(own, extreme)) extreme = own;
    }
  } else {
    thread_local std::vector<int> site, start;  // kept from call to call: the small regions are many
    site.resize(w);
    start.resize(w);
    for (int y = 0; y < h; ++y) row_pass(y, site, start, extreme);
  }
  return extreme;
}

}  // namespace

long largest_squared_distance(const cv::Mat& inside, const cv::Mat& region, int threads) {
  return extreme_squared_distance(inside, region, false, std::max(1, threads));
}

bool no_zero_within(const cv::Mat& inside, cv::Point p, long squared) {
  CV_Assert(inside.type() == CV_8UC1);
  for (long dy = 0; dy * dy < squared; ++dy) {
    // The largest dx with dx^2 + dy^2 < squared: the square root's, then exact.
    long dx = static_cast<long>(std::sqrt(double(squared - 1 - dy * dy)));
    while (dx > 0 && dx * dx + dy * dy >= squared) --dx;
    while ((dx + 1) * (dx + 1) + dy * dy < squared) ++dx;
    const long x0 = std::max(0L, p.x - dx), x1 = std::min<long>(inside.cols, p.x + dx + 1);
    for (const long y : {p.y - dy, p.y + dy})
      if (y >= 0 && y < inside.rows && x0 < x1 &&
          std::memchr(inside.ptr<unsigned char>(static_cast<int>(y)) + x0, 0, static_cast<std::size_t>(x1 - x0)))
        return false;
  }
  return true;
}

bool largest_squared_distance_below(const cv::Mat& inside, const cv::Mat& region, long squared) {
  CV_Assert(inside.type() == CV_8UC1 && region.type() == CV_8UC1 && inside.size() == region.size());
  if (squared <= 0) return false;
  const int a = std::max(1, static_cast<int>(std::sqrt(double(squared)) / 16.0));
  const int columns = (inside.cols + a - 1) / a, rows = (inside.rows + a - 1) / a;
  // Per cell: 0 where it holds a zero pixel of `inside` (255 elsewhere), and 255 where it holds a region pixel.
  cv::Mat cell_inside(rows, columns, CV_8UC1, cv::Scalar(255)), cell_region(rows, columns, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < inside.rows; ++y) {
    const unsigned char* in = inside.ptr<unsigned char>(y);
    const unsigned char* mine = region.ptr<unsigned char>(y);
    unsigned char* zero_cell = cell_inside.ptr<unsigned char>(y / a);
    unsigned char* region_cell = cell_region.ptr<unsigned char>(y / a);
    for (int x = 0; x < inside.cols; ++x) {
      if (in[x] == 0) zero_cell[x / a] = 0;
      if (mine[x] != 0) region_cell[x / a] = 255;
    }
  }
  const long cells = largest_squared_distance(cell_inside, cell_region);
  if (cells < 0) return false;  // no zero pixel, or no region pixel
  const double bound = a * std::sqrt(double(cells)) + (a - 1) * std::sqrt(2.0);
  return bound * (1.0 + 1e-12) < std::sqrt(double(squared));
}

long smallest_squared_distance(const cv::Mat& inside, const cv::Mat& region, int threads) {
  return extreme_squared_distance(inside, region, true, std::max(1, threads));
}

}  // namespace curvesmooth
