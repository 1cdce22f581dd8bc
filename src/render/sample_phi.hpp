#pragma once
#include "mesh/flat_mesh.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace curvesmooth {

/// phi itself at the pixel centres: CV_64FC1 of height x width, pixel (c, r) holds the P1
/// interpolant of phi on the mesh at ((c + 0.5) * pixel, (r + 0.5) * pixel), normalized units
/// (so the sign is rasterize_phi's mask and the value is comparable across meshes that share `pixel`).
/// One pass over the triangles, each visiting the pixel centres it covers.
/// \pre the mesh covers [0, width * pixel] x [0, height * pixel].
cv::Mat sample_phi(const FlatMesh& mesh, const std::vector<double>& phi, int width, int height, double pixel);

}  // namespace curvesmooth
