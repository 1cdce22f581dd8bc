#include "render/rasterize_mesh.hpp"

#include "render/diagonal_contacts.hpp"
#include "render/sample_phi.hpp"

namespace curvesmooth {

cv::Mat rasterize_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel) {
  const cv::Mat values = sample_phi(mesh, phi, width, height, pixel);
  cv::Mat mask;
  cv::compare(values, 0.0, mask, cv::CMP_LT);
  clear_diagonal_contacts(mask, values);
  return mask;
}

}  // namespace curvesmooth
