#pragma once
#include "mesh/flat_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <omp.h>

namespace curvesmooth {

/// Calls visit(row, column, value) for every pixel centre ((c + 0.5) * pixel, (r + 0.5) * pixel) with
/// the P1 interpolant of phi there: a pass over the triangles, each visiting the centres it covers, but those for
/// which skip(t) is true. A centre on an edge shared by two triangles is visited by both with the same value up to
/// round-off; the small tolerance (1e-12 in the barycentric coordinates) makes sure none falls between them. On a
/// large mesh the threads take bands of rows, each reading every triangle in order, so a centre's visits come in
/// triangle order from one thread, as on one: visit may write its pixel without a lock, and the last visit wins.
/// A triangle for which solid(t) is true is not interpolated: fill_run(row, first, last) gets, row by row, the
/// columns whose centres lie in it or within 1e-7 px of it (the caller knows what every such centre reads).
template <class Visit, class Skip, class Solid, class FillRun>
void for_each_pixel_centre(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height,
                           double pixel, Visit visit, Skip skip, Solid solid, FillRun fill_run) {
  const double tolerance = 1e-12;
  constexpr double kBoxSlack = 1e-6;
  constexpr int kTrianglesPerThread = 1 << 16;  // below this a second thread's pass costs more than it saves
#pragma omp parallel if (mesh.triangle_count() > 2 * kTrianglesPerThread)
  {
    const int threads = omp_get_num_threads(), thread = omp_get_thread_num();
    const int band_first = static_cast<int>(static_cast<long>(height) * thread / threads);
    const int band_last = static_cast<int>(static_cast<long>(height) * (thread + 1) / threads) - 1;
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      if (skip(t)) continue;
      const TriangleVertices& v = mesh.triangle[t];
      const Vec2 a = mesh.point[v[0]] / pixel, b = mesh.point[v[1]] / pixel, c = mesh.point[v[2]] / pixel;
      // The centres (c + 0.5, r + 0.5) in the triangle's box grown by kBoxSlack px, which holds every centre the
      // tolerance admits (two weights of -1e-12 put a centre at most about 2e-12 of the box's side outside it, and
      // no triangle is half a million pixels long); a sub-pixel triangle then tries the one or two centres near it,
      // not four.
      const int r0 = std::max(band_first, static_cast<int>(std::ceil(std::min({a.y, b.y, c.y}) - 0.5 - kBoxSlack)));
      const int r1 = std::min(band_last, static_cast<int>(std::floor(std::max({a.y, b.y, c.y}) - 0.5 + kBoxSlack)));
      if (r0 > r1) continue;
      const int c0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x, b.x, c.x}) - 0.5 - kBoxSlack)));
      const int c1 = std::min(width - 1, static_cast<int>(std::floor(std::max({a.x, b.x, c.x}) - 0.5 + kBoxSlack)));
      if (solid(t)) {
        constexpr double kRunSlack = 1e-7;
        const Vec2 corner[3] = {a, b, c};
        for (int r = r0; r <= r1; ++r) {
          // The row's chord: where the centre line y = r + 0.5 crosses the sides. A side along the line is left out:
          // the two others end on it, exactly at its ends.
          const double y = r + 0.5;
          double left = std::numeric_limits<double>::infinity(), right = -left;
          for (int k = 0; k < 3; ++k) {
            const Vec2 p = corner[k], q = corner[(k + 1) % 3];
            if (p.y == q.y || y < std::min(p.y, q.y) || y > std::max(p.y, q.y)) continue;
            const double x = p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y);
            left = std::min(left, x), right = std::max(right, x);
          }
          // No side crosses a row that passes within the box's slack of a corner only. The columns are clamped as
          // doubles before they become ints.
          if (!(left <= right)) continue;
          const double from = std::ceil(left - 0.5 - kRunSlack), to = std::floor(right - 0.5 + kRunSlack);
          if (from > c1 || to < c0) continue;
          const int first = from <= c0 ? c0 : static_cast<int>(from), last = to >= c1 ? c1 : static_cast<int>(to);
          if (first <= last) fill_run(r, first, last);
        }
        continue;
      }
      const double twice_area = cross(b - a, c - a);
      for (int r = r0; r <= r1; ++r) {
        for (int col = c0; col <= c1; ++col) {
          const Vec2 p{col + 0.5, r + 0.5};
          // Barycentric coordinates of the pixel centre.
          const double wa = cross(b - p, c - p) / twice_area;
          const double wb = cross(c - p, a - p) / twice_area;
          const double wc = 1.0 - wa - wb;
          if (wa < -tolerance || wb < -tolerance || wc < -tolerance) continue;
          visit(r, col, wa * phi[v[0]] + wb * phi[v[1]] + wc * phi[v[2]]);
        }
      }
    }
  }
}

template <class Visit>
void for_each_pixel_centre(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height,
                           double pixel, Visit visit) {
  for_each_pixel_centre(
      mesh, phi, width, height, pixel, visit, [](int) { return false; }, [](int) { return false; }, [](int, int, int) {});
}

}  // namespace curvesmooth
