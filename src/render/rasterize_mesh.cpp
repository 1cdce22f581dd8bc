#include "render/rasterize_mesh.hpp"

#include "render/pixel_centres.hpp"

#include <algorithm>
#include <cmath>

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
  for_each_pixel_centre(
      mesh, phi, width, height, pixel,
      [&](int r, int c, double value) { mask.at<unsigned char>(r, c) = value < 0.0 ? 255 : 0; }, writes_only_zeros);
  return mask;
}

}  // namespace curvesmooth
