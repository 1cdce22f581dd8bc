#include "front/mask_boundary.hpp"

#include <cstdint>

namespace curvesmooth {

namespace {
// Directions of a crack edge, counter-clockwise in x-right / y-up axes: +x, +y, -x, -y.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
}  // namespace

std::vector<Polyline> mask_boundary(const cv::Mat& mask) {
  const int w = mask.cols, h = mask.rows;
  auto fg = [&](int c, int r) { return c >= 0 && r >= 0 && c < w && r < h && mask.at<std::uint8_t>(r, c) != 0; };
  const int stride = w + 1;
  // Each lattice vertex has at most two outgoing edges; bit d of out[v] marks direction d.
  std::vector<std::uint8_t> out(static_cast<std::size_t>(stride) * (h + 1), 0);
  auto vertex = [&](int x, int y) { return static_cast<std::size_t>(y) * stride + x; };
  std::size_t edges = 0;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (!fg(c, r)) continue;
      // Foreground on the left in x-right/y-up axes gives outer rings a positive shoelace area.
      if (!fg(c, r - 1)) out[vertex(c, r)] |= 1 << 0, ++edges;              // top: (c,r) -> (c+1,r)
      if (!fg(c + 1, r)) out[vertex(c + 1, r)] |= 1 << 1, ++edges;          // right: (c+1,r) -> (c+1,r+1)
      if (!fg(c, r + 1)) out[vertex(c + 1, r + 1)] |= 1 << 2, ++edges;      // bottom: (c+1,r+1) -> (c,r+1)
      if (!fg(c - 1, r)) out[vertex(c, r + 1)] |= 1 << 3, ++edges;          // left: (c,r+1) -> (c,r)
    }
  }
  std::vector<Polyline> rings;
  for (int y0 = 0; y0 <= h && edges > 0; ++y0) {
    for (int x0 = 0; x0 <= w; ++x0) {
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
