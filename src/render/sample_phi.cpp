#include "render/sample_phi.hpp"

#include "render/pixel_centres.hpp"

#include <limits>

namespace curvesmooth {

cv::Mat sample_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel) {
  // NaN marks a centre no triangle claimed; the mesh covers the rectangle, so none stays NaN.
  cv::Mat values(height, width, CV_64FC1, cv::Scalar(std::numeric_limits<double>::quiet_NaN()));
  for_each_pixel_centre(mesh, phi, width, height, pixel,
                        [&](int r, int c, double value) { values.at<double>(r, c) = value; });
  return values;
}

}  // namespace curvesmooth
