#pragma once
#include "front/pixel_map.hpp"

#include <opencv2/core.hpp>

namespace curvesmooth {

/// When a part of the data too thin for the smoothing radius is kept anyway (issue 14, item 4; docs/SPEC.md
/// section 2, "Thin parts"). Lengths in pixels or in widths, as each name says.
struct ThinPartSettings {
  double elongation = 4.0;        // a part is thin and long when its length is at least this many widths ...
  double min_length_radii = 2.0;  // ... and at least this many radii (shorter: a speck, which goes) ...
  double max_fill = 3.0;          // ... and its area at most this many times length x width (a band or a tree,
                                  // not a network such as pixel noise) ...
  double max_attached = 0.5;      // ... and at most this fraction of its length lies along the body (a part
                                  // sticks out; a sliver along a rough side does not)
  double body_radii = 2.0;        // the body: what the opening keeps, in pieces of at least the area of a disk
                                  // of this many radii (smaller kept pieces are beads of a band, or specks)
  double keep_width = 0.5;        // there lambda keeps bands down to this fraction of the part's width
  int join_gap_px = 1;            // beads (narrow pieces that touch nothing the opening kept and hold a square of
                                  // side 2 g + 1) this many pixels from a piece join it, and the gaps join the data:
                                  // noise that cuts a band where its sides cross leaves beads a pixel apart
};

/// The thin, long parts of a mask and the lambda that keeps them.
struct ThinParts {
  PixelMap lambda_px;  // per pixel (pixel = 1: at(x + 0.5, y + 0.5) reads pixel (x, y)): the lambda floor in pixel
                       // units (2 / the radius kept), held over the parts' box grown by its spread, 0 elsewhere;
                       // empty when there is no thin part
  cv::Mat joined;  // CV_8UC1, 255 at the gaps of the foreground's thin parts, which the data gains; empty when none
  cv::Mat cut;     // the same for the background's (bridges across a crack), which the data loses
  int foreground = 0;  // thin parts of the foreground (bands, tentacles, twigs) ...
  int background = 0;  // ... and of the background (cracks, channels)
};

/// The parts of the foreground and of the background that TV-L1 at radius R (pixels) would remove
/// (narrower than R: what an opening by a disk of diameter R takes away) and that are long: length, the
/// geodesic diameter of the part, at least `elongation` widths and `min_length_radii` radii, where the width
/// is 2 max(distance to the other side) - 1 over the part. Each gets lambda 2 / (keep_width * width) on its
/// pixels and within about R / 2 of them, so that TV-L1 keeps it (a band of width w survives lambda > 2 / w).
/// Beads (see ThinPartSettings::join_gap_px) join the pieces a pixel from them; a kept part's gaps are returned
/// (joined, cut) for the data to close, and get the part's floor.
/// \pre binary is CV_8UC1, non-zero = foreground; radius_px > 0.
ThinParts find_thin_parts(const cv::Mat& binary, double radius_px, const ThinPartSettings& settings = {});

}  // namespace curvesmooth
