#include "front/pixel_components.hpp"

#include "first_exception.hpp"
#include "union_find.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include <omp.h>

namespace curvesmooth {

namespace {

std::uint64_t eight_at(const unsigned char* row, int x) {
  std::uint64_t word;
  std::memcpy(&word, row + x, sizeof word);
  return word;
}

// The first x at or after `x` whose pixel is non-zero (skip_zeros) or zero (skip_non_zeros), else width: eight
// pixels at a time where they allow, then one at a time.
int skip_zeros(const unsigned char* row, int x, int width) {
  while (x + 8 <= width && eight_at(row, x) == 0) x += 8;
  while (x < width && row[x] == 0) ++x;
  return x;
}

int skip_non_zeros(const unsigned char* row, int x, int width) {
  constexpr std::uint64_t kLow = 0x0101010101010101ull, kHigh = 0x8080808080808080ull;
  // A word has a zero byte exactly when (w - kLow) & ~w & kHigh is non-zero.
  while (x + 8 <= width) {
    const std::uint64_t word = eight_at(row, x);
    if (((word - kLow) & ~word & kHigh) != 0) break;
    x += 8;
  }
  while (x < width && row[x] != 0) ++x;
  return x;
}

}  // namespace

int next_pixel(const unsigned char* row, int x, int end, RunPixels pixels) {
  return pixels == RunPixels::NonZero ? skip_zeros(row, x, end) : skip_non_zeros(row, x, end);
}

namespace {

// Appends the runs of rows [y0, y1) to `runs`, and each row's first run's index in `runs` to row_first[y].
void scan_rows(const cv::Mat& image, int y0, int y1, RunPixels pixels, std::vector<RunComponents::Run>& runs,
               std::vector<int>& row_first) {
  const RunPixels other = pixels == RunPixels::NonZero ? RunPixels::Zero : RunPixels::NonZero;
  const int width = image.cols;
  for (int y = y0; y < y1; ++y) {
    row_first[y] = static_cast<int>(runs.size());
    const unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = 0; x < width;) {
      x = next_pixel(row, x, width, pixels);
      if (x == width) break;
      const int start = x;
      x = next_pixel(row, x, width, other);
      runs.push_back({y, start, x});
    }
  }
}

// An image of fewer pixels is scanned on the calling thread (the team's start costs more than its rows).
constexpr long kTeamPixels = 1L << 20;

}  // namespace

RunComponents run_components(const cv::Mat& image, int connectivity, RunPixels pixels) {
  CV_Assert(image.type() == CV_8UC1 && (connectivity == 4 || connectivity == 8));
  RunComponents found;
  std::vector<RunComponents::Run>& runs = found.runs;
  std::vector<int> row_first(static_cast<std::size_t>(image.rows) + 1, 0);
  const int team = omp_in_parallel() ? 1 : omp_get_max_threads();
  if (team == 1 || static_cast<long>(image.total()) < kTeamPixels) {
    scan_rows(image, 0, image.rows, pixels, runs, row_first);
  } else {
    // Each thread scans a range of rows into a list of its own; the lists in row order are the serial scan's runs.
    std::vector<std::vector<RunComponents::Run>> strips(team);
    std::vector<std::pair<int, int>> rows(team, {0, 0});  // each list's rows (the runtime may give fewer threads)
    FirstException failure;
#pragma omp parallel num_threads(team)
    failure.run([&] {
      const int member = omp_get_thread_num(), members = omp_get_num_threads();
      const int y0 = static_cast<int>(static_cast<long>(image.rows) * member / members);
      const int y1 = static_cast<int>(static_cast<long>(image.rows) * (member + 1) / members);
      rows[member] = {y0, y1};
      scan_rows(image, y0, y1, pixels, strips[member], row_first);
    });
    failure.rethrow();
    std::size_t total = 0;
    for (const auto& strip : strips) total += strip.size();
    runs.reserve(total);
    for (int member = 0; member < team; ++member) {  // a list's row offsets were relative to it
      const int base = static_cast<int>(runs.size());
      for (int y = rows[member].first; y < rows[member].second; ++y) row_first[y] += base;
      runs.insert(runs.end(), strips[member].begin(), strips[member].end());
    }
  }
  row_first[image.rows] = static_cast<int>(runs.size());
  // Union-find over the runs, each joined to the runs of the row above that it touches (8-connectivity: diagonal
  // neighbours too, so a run reaches one column further each way); components numbered in run order.
  UnionFind sets(static_cast<int>(runs.size()));
  const int reach = connectivity == 8 ? 1 : 0;
  for (int y = 1; y < image.rows; ++y) {
    int above = row_first[y - 1];
    const int above_end = row_first[y];
    for (int k = row_first[y]; k < row_first[y + 1]; ++k) {
      // The runs above that end before this one's reach are behind every later run of this row too.
      while (above < above_end && runs[above].x1 + reach <= runs[k].x0) ++above;
      for (int a = above; a < above_end && runs[a].x0 < runs[k].x1 + reach; ++a) sets.join(a, k);
    }
  }
  found.component = sets.numbered(found.count);
  return found;
}

ComponentRuns component_runs(const RunComponents& components) {
  ComponentRuns grouped;
  const int count = components.count;
  grouped.area.assign(count, 0);
  grouped.begin.assign(static_cast<std::size_t>(count) + 1, 0);
  std::vector<cv::Point> low(count, cv::Point(INT_MAX, INT_MAX)), high(count, cv::Point(-1, -1));
  for (std::size_t k = 0; k < components.runs.size(); ++k) {
    const RunComponents::Run& run = components.runs[k];
    const int c = components.component[k];
    grouped.area[c] += run.x1 - run.x0;
    low[c] = cv::Point(std::min(low[c].x, run.x0), std::min(low[c].y, run.y));
    high[c] = cv::Point(std::max(high[c].x, run.x1 - 1), std::max(high[c].y, run.y));
    ++grouped.begin[c + 1];
  }
  grouped.box.resize(count);
  for (int c = 0; c < count; ++c) {
    grouped.box[c] = cv::Rect(low[c].x, low[c].y, high[c].x - low[c].x + 1, high[c].y - low[c].y + 1);
    grouped.begin[c + 1] += grouped.begin[c];
  }
  grouped.order.resize(components.runs.size());
  std::vector<int> next(grouped.begin.begin(), grouped.begin.end() - 1);
  for (std::size_t k = 0; k < components.runs.size(); ++k)
    grouped.order[next[components.component[k]]++] = static_cast<int>(k);
  return grouped;
}

cv::Mat ComponentRuns::mask(const RunComponents& components, int c, const cv::Rect& window) const {
  cv::Mat out(window.size(), CV_8UC1, cv::Scalar(0));
  for (int e = begin[c]; e < begin[c + 1]; ++e) components.runs[order[e]].fill(out, 255, window.tl());
  return out;
}

cv::Mat components_at_least(const cv::Mat& image, int connectivity, double min_area) {
  const RunComponents found = run_components(image, connectivity);
  std::vector<long> area(static_cast<std::size_t>(found.count), 0);
  for (std::size_t k = 0; k < found.runs.size(); ++k) area[found.component[k]] += found.runs[k].x1 - found.runs[k].x0;
  cv::Mat kept(image.size(), CV_8UC1, cv::Scalar(0));
  for (std::size_t k = 0; k < found.runs.size(); ++k)
    if (static_cast<double>(area[found.component[k]]) >= min_area) found.runs[k].fill(kept, 255);
  return kept;
}

}  // namespace curvesmooth
