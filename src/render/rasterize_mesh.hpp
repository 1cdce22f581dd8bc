#pragma once
#include "mesh/flat_mesh.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// The smoothed mask: pixel (c, r) is 255 when phi, interpolated (P1) on the mesh at the pixel
/// centre ((c + 0.5) * pixel, (r + 0.5) * pixel) in normalized units, is negative; else 0.
cv::Mat rasterize_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel);

}  // namespace curvesmooth
