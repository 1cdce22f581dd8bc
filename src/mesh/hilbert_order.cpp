#include "mesh/hilbert_order.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include <omp.h>

namespace curvesmooth {

namespace {

constexpr int kOrder = 24;  // cells per side 2^24: 1/8192 px at 2048 px, far below the finest mesh size

std::uint32_t cell(double value, double side) {
  const double scaled = std::floor(value / side * static_cast<double>(1u << kOrder));
  return static_cast<std::uint32_t>(std::clamp(scaled, 0.0, static_cast<double>((1u << kOrder) - 1)));
}

// The curve's state before a level: whether the lower bits are read with x and y swapped, and complemented. A level
// with quadrant bit ry = 0 swaps them, and complements them when rx = 1 too (the quadrant turned so that the curve's
// pieces join end to end). Two levels a look-up: per state and four raw bits (x and y of the higher level, then
// of the lower), the two levels' digits and the state after them.
struct TwoLevels {
  std::uint8_t digits[4][16];
  std::uint8_t next[4][16];
};

constexpr TwoLevels two_level_table() {
  TwoLevels table{};
  for (int state = 0; state < 4; ++state)
    for (int bits = 0; bits < 16; ++bits) {
      int swapped = state & 1, complemented = state >> 1, digits = 0;
      for (int level = 1; level >= 0; --level) {
        const int bx = (bits >> (2 * level + 1)) & 1, by = (bits >> (2 * level)) & 1;
        const int rx = (swapped ? by : bx) ^ complemented, ry = (swapped ? bx : by) ^ complemented;
        digits = 4 * digits + ((3 * rx) ^ ry);
        if (ry == 0) {
          swapped ^= 1;
          if (rx == 1) complemented ^= 1;
        }
      }
      table.digits[state][bits] = static_cast<std::uint8_t>(digits);
      table.next[state][bits] = static_cast<std::uint8_t>(swapped | (complemented << 1));
    }
  return table;
}

constexpr TwoLevels kTwoLevels = two_level_table();

}  // namespace

std::uint64_t hilbert_index(double x, double y, double width, double height) {
  const std::uint32_t cx = cell(x, width), cy = cell(y, height);
  std::uint64_t index = 0;
  int state = 0;
  for (int shift = kOrder - 2; shift >= 0; shift -= 2) {
    const int bits = static_cast<int>(((cx >> shift) & 2) << 2 | ((cy >> shift) & 2) << 1 | ((cx >> shift) & 1) << 1 |
                                      ((cy >> shift) & 1));
    index = (index << 4) | kTwoLevels.digits[state][bits];
    state = kTwoLevels.next[state][bits];
  }
  return index;
}

std::vector<std::size_t> hilbert_order(const std::vector<Vec2>& points, double width, double height) {
  const std::size_t n = points.size();
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(n), buffer(n);
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) keyed[k] = {hilbert_index(points[k].x, points[k].y, width, height), k};
  // By the keys' 48 bits, a stable counting pass over each 12-bit digit from the lowest (std::sort of 1.8 M pairs
  // took 0.07 s on the tile); within a run of equal keys the points stay in index order, then go by (x, y). A pass
  // on several threads places every entry where the serial pass would: each thread counts the digits of a
  // contiguous chunk, a bucket's entries go chunk by chunk, and each thread scatters its chunk in order.
  constexpr int kDigitBits = 12, kDigits = 2 * kOrder / kDigitBits;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  // The entries in contiguous chunks, one a thread; the per-chunk counts made here, outside the regions (an
  // allocation's failure is an exception, which may not leave one).
  const long chunks = omp_in_parallel() || count <= (1 << 16) ? 1 : omp_get_max_threads();
  const auto chunk_begin = [&](long chunk) { return count * chunk / chunks; };
  std::vector<std::size_t> start(kBuckets * chunks);  // per chunk, per bucket: where its next entry goes
  for (int digit = 0; digit < kDigits; ++digit) {
    const int shift = digit * kDigitBits;
    const auto bucket = [&](const std::pair<std::uint64_t, std::size_t>& entry) {
      return (entry.first >> shift) & (kBuckets - 1);
    };
    const auto count_chunk = [&](long chunk) {
      std::size_t* const mine = start.data() + chunk * kBuckets;
      for (long k = chunk_begin(chunk), end = chunk_begin(chunk + 1); k < end; ++k) ++mine[bucket(keyed[k])];
    };
    const auto scatter_chunk = [&](long chunk) {
      std::size_t* const mine = start.data() + chunk * kBuckets;
      for (long k = chunk_begin(chunk), end = chunk_begin(chunk + 1); k < end; ++k)
        buffer[mine[bucket(keyed[k])]++] = keyed[k];
    };
    std::fill(start.begin(), start.end(), 0);
    // One chunk (a crop's mesh) goes without a region and its scan without the loop over chunks: a crop-sized call
    // (700 points, one thread) had gone from 28 to 45 us with them.
    if (chunks == 1) {
      count_chunk(0);
    } else {
#pragma omp parallel for schedule(static)
      for (long chunk = 0; chunk < chunks; ++chunk) count_chunk(chunk);
    }
    // Each slot becomes the entries placed before it, bucket by bucket and within a bucket chunk by chunk.
    std::size_t placed = 0;
    if (chunks == 1) {
      for (std::size_t b = 0; b < kBuckets; ++b) {
        const std::size_t entries = start[b];
        start[b] = placed;
        placed += entries;
      }
    } else {
      for (std::size_t b = 0; b < kBuckets; ++b)
        for (long chunk = 0; chunk < chunks; ++chunk) {
          const std::size_t entries = start[chunk * kBuckets + b];
          start[chunk * kBuckets + b] = placed;
          placed += entries;
        }
    }
    if (chunks == 1) {
      scatter_chunk(0);
    } else {
#pragma omp parallel for schedule(static)
      for (long chunk = 0; chunk < chunks; ++chunk) scatter_chunk(chunk);
    }
    keyed.swap(buffer);
  }
  for (std::size_t first = 0; first < n;) {
    std::size_t end = first + 1;
    while (end < n && keyed[end].first == keyed[first].first) ++end;
    if (end - first > 1)
      std::sort(keyed.begin() + first, keyed.begin() + end, [&](const auto& a, const auto& b) {
        const Vec2 p = points[a.second], q = points[b.second];
        return std::tie(p.x, p.y, a.second) < std::tie(q.x, q.y, b.second);
      });
    first = end;
  }
  std::vector<std::size_t> order(n);
#pragma omp parallel for schedule(static) if (count > (1 << 16))
  for (long k = 0; k < count; ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace curvesmooth
