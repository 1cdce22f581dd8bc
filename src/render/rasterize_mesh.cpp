#include "render/rasterize_mesh.hpp"

#include "render/pixel_centres.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace curvesmooth {

cv::Mat rasterize_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel) {
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  // A triangle whose three values are all at least 1e-6 of the largest |phi| writes only zeros, which the mask
  // holds already, and skipping it changes no pixel: where a neighbour visits a centre on their shared edge (its
  // opposite vertex's weight within the 1e-12 tolerance), the neighbour's value is at least 1e-6 max |phi| minus
  // 1e-12 of it times the triangles' aspect ratio, still positive. That is most of the outside of the curves.
  double largest = 0.0;
  for (const double value : phi) largest = std::max(largest, std::abs(value));
  const double outside = 1e-6 * largest;
  const auto writes_only_zeros = [&](int t) {
    const TriangleVertices& v = mesh.triangle[t];
    return phi[v[0]] >= outside && phi[v[1]] >= outside && phi[v[2]] >= outside;
  };
  // A triangle whose three values are all below -1e-2 max |phi| is filled by rows without interpolating (most of the
  // inside of the curves: at 4096 px, 30 ms of two divisions per centre). The same mask: every triangle that holds a
  // centre within 1e-7 px of it shares a vertex with it (the meshes' angles and sizes are bounded below), so the
  // P1 value there is at most -1e-2 max |phi| plus its gradient (2 max |phi| over the triangle's height) times the
  // centre's distance to that vertex: negative, whichever triangle visits the centre last.
  const double inside = -1e-2 * largest;
  const auto writes_only_ones = [&](int t) {
    const TriangleVertices& v = mesh.triangle[t];
    return phi[v[0]] < inside && phi[v[1]] < inside && phi[v[2]] < inside;  // none when phi is all 0
  };
  for_each_pixel_centre(
      mesh, phi, width, height, pixel,
      [&](int r, int c, double value) { mask.at<unsigned char>(r, c) = value < 0.0 ? 255 : 0; }, writes_only_zeros,
      writes_only_ones, [&](int r, int first, int last) { std::memset(mask.ptr(r) + first, 255, last - first + 1); });
  return mask;
}

}  // namespace curvesmooth
