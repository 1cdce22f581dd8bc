#include "render/rasterize_mesh.hpp"

#include "render/pixel_centres.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace curvesmooth {

namespace {

// Whether every triangle is at least `height` high: twice its area at least `height` times its longest side.
bool no_thinner_than(const FlatMesh& mesh, double height) {
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    const Vec2 a = mesh.point[v[0]], b = mesh.point[v[1]], c = mesh.point[v[2]];
    const double longest_squared = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
    const double twice_area = 2.0 * mesh.area[t];
    if (!(twice_area * twice_area >= height * height * longest_squared)) return false;
  }
  return true;
}

}  // namespace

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
  // inside of the curves: at 4096 px, 30 ms of two divisions per centre), when no triangle of the mesh is thinner
  // than 1e-3 px (the product's meshes: sides of 1/4 px and more, angles bounded). The same mask then: a centre
  // within 1e-7 px of such a triangle lies in a triangle that shares a vertex with it (its neighbours cover a band
  // as wide as their heights around it), where the P1 value is at most -1e-2 max |phi| plus the gradient (at most
  // 2 max |phi| over 1e-3 px) times 1e-7 px: negative, whichever triangle visits the centre last.
  const double inside = -1e-2 * largest;
  const bool fills = no_thinner_than(mesh, 1e-3 * pixel);
  const auto writes_only_ones = [&](int t) {
    const TriangleVertices& v = mesh.triangle[t];
    return fills && phi[v[0]] < inside && phi[v[1]] < inside && phi[v[2]] < inside;  // none when phi is all 0
  };
  for_each_pixel_centre(
      mesh, phi, width, height, pixel,
      [&](int r, int c, double value) { mask.at<unsigned char>(r, c) = value < 0.0 ? 255 : 0; }, writes_only_zeros,
      writes_only_ones, [&](int r, int first, int last) { std::memset(mask.ptr(r) + first, 255, last - first + 1); });
  return mask;
}

}  // namespace curvesmooth
