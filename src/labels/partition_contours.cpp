#include "labels/partition_contours.hpp"

#include "geometry/rings.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/flat_mesh.hpp"

#include <algorithm>

namespace curvesmooth {

std::vector<Contour> field_contours(const cv::Mat& d, cv::Point origin) {
  const int w = d.cols, h = d.rows;
  double highest = 0.0;
  cv::minMaxLoc(d, nullptr, &highest);
  if (highest < 0.0) {  // inside everywhere: marching finds no crossing, the ring is the crop's outline
    const double x0 = origin.x, y0 = origin.y;
    return {Contour{{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}, false, -1}};
  }
  // Node coordinates along each axis: the crop's side, the pixel centres, the other side.
  auto axis = [](int n) {
    std::vector<double> t{0.0};
    for (int k = 0; k < n; ++k) t.push_back(k + 0.5);
    t.push_back(n);
    return t;
  };
  const std::vector<double> xs = axis(w), ys = axis(h);
  const int nx = w + 2, ny = h + 2;
  std::vector<Vec2> point;
  std::vector<double> value;
  point.reserve(static_cast<std::size_t>(nx) * ny);
  value.reserve(point.capacity());
  for (int j = 0; j < ny; ++j) {
    const double* row = d.ptr<double>(std::clamp(j - 1, 0, h - 1));
    for (int i = 0; i < nx; ++i) {
      point.push_back({xs[i], ys[j]});
      value.push_back(row[std::clamp(i - 1, 0, w - 1)]);
    }
  }
  std::vector<TriangleVertices> triangle;
  triangle.reserve(2 * static_cast<std::size_t>(nx - 1) * (ny - 1));
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i, b = a + 1, c = a + nx + 1, e = a + nx;
      triangle.push_back({a, b, c});
      triangle.push_back({a, c, e});
    }
  const FlatMesh mesh = make_flat_mesh(w, h, std::move(point), std::move(triangle));
  // Translated inside zero_contour, so that neighbouring labels' crops give their shared edges the same bits.
  return nest_rings(zero_contour(mesh, value, Vec2{static_cast<double>(origin.x), static_cast<double>(origin.y)}), 1.0);
}

}  // namespace curvesmooth
