#pragma once
// The one conversion between the fidelity weight and the smoothing scale in pixels (docs/SPEC.md section 2):
// a disk of radius r survives when r > 2 / lambda, which is R = 2 / (lambda * pixel) pixels.

namespace curvesmooth {

/// 2 / (lambda * pixel) in pixels, for lambda in normalized units and the pixel size p = 1 / max(width,
/// height); 0 when lambda or pixel is not positive.
inline double critical_radius_px(double lambda, double pixel) {
  return lambda > 0.0 && pixel > 0.0 ? 2.0 / (lambda * pixel) : 0.0;
}

/// Its inverse, the lambda (normalized) for a radius R in pixels: 2 / (R * pixel), the same expression, since the
/// relation R lambda pixel = 2 is symmetric in R and lambda.
inline double lambda_for_radius_px(double radius_px, double pixel) { return critical_radius_px(radius_px, pixel); }

}  // namespace curvesmooth
