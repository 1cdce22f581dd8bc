#include "render/rasterize_mesh.hpp"

#include "render/pixel_centres.hpp"

namespace curvesmooth {

cv::Mat rasterize_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel) {
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  for_each_pixel_centre(mesh, phi, width, height, pixel, [&](int r, int c, double value) {
    mask.at<unsigned char>(r, c) = value < 0.0 ? 255 : 0;
  });
  return mask;
}

}  // namespace curvesmooth
