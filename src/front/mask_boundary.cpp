#include "front/mask_boundary.hpp"

#include "front/pixel_components.hpp"
#include "uninitialized_vector.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

#include <omp.h>

namespace curvesmooth {

namespace {
// Directions of a crack edge, counter-clockwise in x-right / y-up axes: +x, +y, -x, -y.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// Below this many pixels the edges are marked on the calling thread (a label's crop): a team costs more.
constexpr long kParallelPixels = 1L << 18;

// The outgoing crack edges at the lattice vertices of row y (x = 0 .. w), bit d for direction d, from the pixel
// rows above (y - 1) and below (y), as 0/1 bytes padded with a background pixel at both ends (above[0] is x = -1).
// With A(x) = above, B(x) = below: the top edge of pixel (x, y) leaves (x, y) along +x when B(x) and not A(x); the
// right edge of pixel (x - 1, y) along +y when B(x - 1) and not B(x); the bottom edge of pixel (x - 1, y - 1) along
// -x when A(x - 1) and not B(x - 1); the left edge of pixel (x, y - 1) along -y when A(x) and not A(x - 1). That is
// each pixel's four edges with the foreground on their left, the rule that gives outer rings a positive area.
// Returns the number of edges.
long mark_vertex_row(const std::uint8_t* above, const std::uint8_t* below, int w, std::uint8_t* out) {
  long edges = 0;
  for (int x = 0; x <= w; ++x) {
    const unsigned a = above[x + 1], a_left = above[x], b = below[x + 1], b_left = below[x];
    const unsigned bits = (b & (a ^ 1u)) | ((b_left & (b ^ 1u)) << 1) | ((a_left & (b_left ^ 1u)) << 2) |
                          ((a & (a_left ^ 1u)) << 3);
    out[x] = static_cast<std::uint8_t>(bits);
    edges += (bits & 1u) + ((bits >> 1) & 1u) + ((bits >> 2) & 1u) + (bits >> 3);
  }
  return edges;
}

// Pixel row r as 0/1 bytes with a background pixel at both ends; a row outside the image is all background.
void padded_row(const cv::Mat& mask, int r, std::uint8_t* row) {
  const int w = mask.cols;
  row[0] = row[w + 1] = 0;
  if (r < 0 || r >= mask.rows) {
    std::memset(row + 1, 0, static_cast<std::size_t>(w));
    return;
  }
  const std::uint8_t* pixels = mask.ptr<std::uint8_t>(r);
  for (int c = 0; c < w; ++c) row[c + 1] = pixels[c] != 0;
}

}  // namespace

std::vector<Polyline> mask_boundary(const cv::Mat& mask) {
  const int w = mask.cols, h = mask.rows;
  const int stride = w + 1;
  // Each lattice vertex has at most two outgoing edges; bit d of out[v] marks direction d. Every vertex row is
  // written from the two pixel rows beside it, so the rows are independent: all threads on a large mask.
  UninitializedVector<std::uint8_t> out(static_cast<std::size_t>(stride) * (h + 1));
  auto vertex = [&](int x, int y) { return static_cast<std::size_t>(y) * stride + x; };
  long edges = 0;
  const bool team = static_cast<long>(w) * h >= kParallelPixels;
  const int members = team ? omp_get_max_threads() : 1;
  // Each member's two padded pixel rows, made before the region (an allocation that failed inside would terminate).
  std::vector<std::vector<std::uint8_t>> rows(2 * static_cast<std::size_t>(members),
                                              std::vector<std::uint8_t>(static_cast<std::size_t>(w) + 2));
#pragma omp parallel num_threads(members) if (team) reduction(+ : edges)
  {
    std::vector<std::uint8_t>& above = rows[2 * omp_get_thread_num()];
    std::vector<std::uint8_t>& below = rows[2 * omp_get_thread_num() + 1];
    int below_row = -2;  // the pixel row `below` holds, so that a thread's consecutive vertex rows read each row once
#pragma omp for schedule(static)
    for (int y = 0; y <= h; ++y) {
      if (below_row == y - 1) {
        above.swap(below);
      } else {
        padded_row(mask, y - 1, above.data());
      }
      padded_row(mask, y, below.data());
      below_row = y;
      edges += mark_vertex_row(above.data(), below.data(), w, &out[vertex(0, y)]);
    }
  }
  std::vector<Polyline> rings;
  for (int y0 = 0; y0 <= h && edges > 0; ++y0) {
    const std::uint8_t* row = &out[vertex(0, y0)];
    // The vertices with edges left, skipping the empty stretches eight at a time.
    for (int x0 = next_pixel(row, 0, stride, RunPixels::NonZero); x0 < stride;
         x0 = next_pixel(row, x0 + 1, stride, RunPixels::NonZero)) {
      while (out[vertex(x0, y0)] != 0) {
        // Trace one ring from its first edge (x0, y0, d0) until the turn rule picks that edge again.
        int d0 = 0;
        while (!(out[vertex(x0, y0)] & (1 << d0))) ++d0;
        out[vertex(x0, y0)] &= static_cast<std::uint8_t>(~(1 << d0));
        --edges;
        Polyline ring{{static_cast<double>(x0), static_cast<double>(y0)}};
        int x = x0 + kDx[d0], y = y0 + kDy[d0], direction = d0;
        for (;;) {
          const bool at_start = (x == x0 && y == y0);
          std::uint8_t& bits = out[vertex(x, y)];
          // At a vertex shared by two diagonal pixels prefer the left turn, then straight, then right:
          // that keeps each ring tight around its own pixels.
          const int order[3] = {(direction + 1) % 4, direction, (direction + 3) % 4};
          int next = -1;
          for (int d : order) {
            if ((bits & (1 << d)) || (at_start && d == d0)) {
              next = d;
              break;
            }
          }
          if (next < 0) break;  // unreachable for a crack-edge set: every vertex balances in and out
          if (at_start && next == d0) {
            if (direction == d0) ring.erase(ring.begin());  // the start was mid-run, not a corner
            break;
          }
          bits &= static_cast<std::uint8_t>(~(1 << next));
          --edges;
          if (next != direction) ring.push_back({static_cast<double>(x), static_cast<double>(y)});
          direction = next;
          x += kDx[next];
          y += kDy[next];
        }
        rings.push_back(std::move(ring));
      }
    }
  }
  return rings;
}

}  // namespace curvesmooth
