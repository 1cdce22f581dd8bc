#include "render/rasterize_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

cv::Mat rasterize_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel) {
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  // A pixel centre on an edge shared by two triangles gets the same P1 value from both, up to
  // round-off; the small tolerance makes sure none falls between them.
  const double tolerance = 1e-12;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const Vec2 a = mesh.point[v[0]] / pixel, b = mesh.point[v[1]] / pixel, c = mesh.point[v[2]] / pixel;
    const int c0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}) - 0.5)));
    const int c1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}) - 0.5)));
    const int r0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}) - 0.5)));
    const int r1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}) - 0.5)));
    const double twice_area = cross(b - a, c - a);
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        const Vec2 p{col + 0.5, r + 0.5};
        // Barycentric coordinates of the pixel centre.
        const double wa = cross(b - p, c - p) / twice_area;
        const double wb = cross(c - p, a - p) / twice_area;
        const double wc = 1.0 - wa - wb;
        if (wa < -tolerance || wb < -tolerance || wc < -tolerance) continue;
        const double value = wa * phi[v[0]] + wb * phi[v[1]] + wc * phi[v[2]];
        mask.at<unsigned char>(r, col) = value < 0.0 ? 255 : 0;
      }
    }
  }
  return mask;
}

}  // namespace curvesmooth
