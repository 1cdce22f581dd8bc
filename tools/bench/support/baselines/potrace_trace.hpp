#pragma once
#include "level_set/signed_distance.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace curvesmooth::baselines {

/// Potrace (Debian's `potrace` command, Selinger's tracer) as a peer: the mask written as a PBM, traced with
/// `-b geojson`, and its polygons (Bezier curves flattened by potrace) read back.
struct PotraceSettings {
  int turdsize = 2;        // -t: paths enclosing up to this many pixels are dropped (specks and pinholes)
  double alphamax = 1.0;   // -a: corner threshold; 0 keeps every corner, 1.334 makes none
  double opttolerance = 0.2;  // -O: curve optimization tolerance (potrace's default)
};

/// True when `potrace` runs (checked once per call; the bench skips the peer otherwise).
bool potrace_available();

/// Traces `mask` (CV_8UC1, non-zero = foreground). Rings in pixel units of the mask (x right, y down, pixel
/// (c, r) = [c, c+1) x [r, r+1)), outer rings and holes, to be read by the even-odd rule. `work_dir` holds the
/// PBM while potrace runs. \throw std::runtime_error if potrace fails or its output cannot be read.
std::vector<Polyline> potrace_trace(const cv::Mat& mask, const PotraceSettings& settings, const std::string& work_dir);

}  // namespace curvesmooth::baselines
