#pragma once
#include "front/pixel_map.hpp"

#include <opencv2/core.hpp>

namespace curvesmooth {

/// What clear_isolated_specks removed from the data mask.
struct ClearedSpecks {
  int components = 0;  // foreground components cleared
  int holes = 0;       // holes filled
};

/// Clears from the data mask the components and holes that every minimizer of TV-L1 at radius R removes
/// (docs/SPEC.md section 2, "Isolated specks"), so that the mesh and the solver never see them. A component K
/// (8-connected, which is the conservative choice: larger components) is cleared when
/// - it is isolated: every other foreground pixel is more than 2 R from it (pixel squares' distance), so that no
///   minimizer reaches from K to other data (a minimizer lies within R of the data: docs/SPEC.md, "The box"), and
/// - it is below the critical disk: |K| < pi r^2, r = 2 / the largest lambda within 2 R of it (the floor that keeps
///   thin parts raises it), or, when K is within R of the image's border, where a minimizer's perimeter is free,
///   below min(pi r^2 / 4, r h / 2) with h the shorter side, and never when what lies within R of K could be half
///   the image (the same bounds as the sub-critical rule, geometry/subcritical_rings.hpp).
/// Then keeping any part of K costs more perimeter than its fidelity gains, and the minimizers with and without K
/// in the data are the same sets. Holes: the same for the background's components that do not touch the border.
/// \param lambda_floor_px lambda floor in pixel units (2 / the radius kept) over image pixels, or empty.
/// \pre mask is CV_8UC1, 255 / 0; radius_px > 0.
ClearedSpecks clear_isolated_specks(cv::Mat& mask, double radius_px, const PixelMap& lambda_floor_px);

}  // namespace curvesmooth
