#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth {

/// How `--radius auto` reads the smoothing radius from a mask (issue 14, item 3; docs/SPEC.md section 2,
/// "The radius read from the data"). Lengths in pixels.
struct NoiseScaleSettings {
  int fit_half_window = 8;       // the boundary is fitted by a quadratic over +-this many chain samples
  double digitization_px = 0.23;  // what the fit leaves on a clean pixel outline (measured: 0.22 to 0.24)
  double boundary_factor = 7.5;  // radius per pixel of boundary noise
  double speck_factor = 1.5;     // radius per pixel of the largest speck's inscribed radius (a disk goes below R)
  double speck_gap = 3.0;        // specks lie below a gap of at least this ratio in the regions' equivalent radii ...
  int min_specks = 3;            // ... and are at least this many
  double compact_fill = 4.0;     // a speck's area is at most this many disks of its inscribed radius (longer
                                 // regions are pieces of objects)
  double speck_median_px = 4.0;  // ... and the median of their equivalent radii is at most this (px): noise specks
                                 // are mostly a few pixels across, dots and nuclei are larger
  double min_radius_px = 2.0;    // the radius never goes below this ...
  double max_radius_px = 16.0;   // ... nor above this
};

/// What the noise of a mask looks like, and the radius read from it.
struct NoiseScale {
  double boundary_px = 0.0;  // median distance of the boundary to its local quadratic fit, less the digitization
                             // floor in quadrature: the amplitude of the wiggle
  double speck_px = 0.0;     // the largest inscribed radius among the specks (small components and holes)
  double radius_px = 0.0;    // max(boundary_factor * boundary_px, speck_factor * speck_px), clamped to
                             // [min_radius_px, max_radius_px]
};

/// Reads the noise of a binary mask. The quadratic fit is exact on circles to second order, so small round
/// objects do not count as wiggle. Specks are the many compact regions far smaller than the rest (a gap of
/// speck_gap in their equivalent radii, with at least min_specks below it, the largest region counted when it is
/// long) and mostly a few pixels across (their median at most speck_median_px), so a mask of small nuclei or dots
/// does not read its own objects as specks; otherwise there are no specks.
/// \pre binary is CV_8UC1, non-zero = foreground.
NoiseScale estimate_noise_scale(const cv::Mat& binary, const NoiseScaleSettings& settings = {});

}  // namespace curvesmooth
