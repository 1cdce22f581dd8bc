#pragma once
#include "mesh/flat_mesh.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// The smoothed mask: pixel (c, r) is 255 when phi, interpolated (P1) on the mesh at the pixel
/// centre ((c + 0.5) * pixel, (r + 0.5) * pixel) in normalized units, is negative; else 0. Where two
/// foreground pixels would touch only at a corner that phi puts outside, the one nearer the boundary
/// is cleared (clear_diagonal_contacts), so the mask's components and holes are the contours'.
cv::Mat rasterize_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel);

}  // namespace curvesmooth
