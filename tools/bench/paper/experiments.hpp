#pragma once
// The paper's experiments (SPEC.md section 6): the inputs, the paper's own figures, the masks the peers see.
#include "geometry/polyline.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace curvesmooth::bench {

constexpr double kMinSize = 0.00625;  // adaptive floor: half the finest uniform size of the paper's tables

// The paper's figures (SPEC.md section 6): side-2 domain, 2009 hardware, CPU s = solver iterations only.
struct PaperRow {
  int nodes;
  double seconds;
  double energy;
};
struct PaperFigures {
  std::vector<std::optional<PaperRow>> uniform;  // h = 0.05, 0.025, 0.0125
  std::vector<PaperRow> adaptive;                // per cycle
};

struct Experiment {
  std::string name;              // gallery file stem
  std::string description;
  std::vector<Polyline> noisy;   // the input curves, normalized units in [0, 1]^2
  std::vector<Polyline> clean;   // the clean shape (empty: unknown)
  double lambda = 0.0;
  std::optional<PaperFigures> paper;
  cv::Mat mask;                  // the input as a mask for the peers and the gallery
  int gallery_scale = 1;
};

/// Every experiment, its masks rasterized at image_px; reads samples/ under CURVESMOOTH_SOURCE_DIR.
std::vector<Experiment> experiments(int image_px);

/// Area enclosed by the curves (one outer ring per shape).
double total_area(const std::vector<Polyline>& curves);

}  // namespace curvesmooth::bench
