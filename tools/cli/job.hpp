#pragma once
// What the command line asks for: the checked settings, and the files of each input.
#include "messages.hpp"

#include <curvesmooth/curvesmooth.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace curvesmooth::cli {

namespace fs = std::filesystem;

// Everything the command line sets, already checked.
struct Settings {
  curvesmooth::Options options;
  curvesmooth::ThresholdOptions threshold;
  std::string threshold_text = "otsu";
  double simplify_px = 0.0;
  int overlay_scale = 1;
  curvesmooth::ContourFormat folder_contour_format = curvesmooth::ContourFormat::Json;
  int jobs = 0;
  bool threads_given = false;  // --threads N > 0; else --jobs (all cores) for one file, cores / workers in folder mode
  bool quiet = false;
  bool verbose = false;      // --verbose: the summary line also names the radius used and what it was read from
  bool labels = false;       // --labels: a label image, each label smoothed on its own (issue 7)
  int background_label = 0;  // --background-label
  curvesmooth::BackgroundRule background_rule = curvesmooth::BackgroundRule::TouchingGroups;  // --background-rule
  int precision = 3;         // --precision: decimals of contour coordinates (-1: exact)
  // A progress line per adaptive cycle: 0 none, 1 once a file has taken kProgressAfterSeconds (a single file
  // with stderr on a terminal), 2 from the first cycle (--progress).
  int progress = 0;
  bool world = false;  // --world: GeoJSON contours in the input's map coordinates, with its CRS
  bool polish_given = false, data_sigma_given = false, threshold_given = false;  // for the warnings
};

// The outputs of one input; empty paths are not written.
struct ContourFile {
  fs::path path;
  curvesmooth::ContourFormat format = curvesmooth::ContourFormat::Json;
};

struct Job {
  std::string input;  // as the user would write it (folder / name)
  fs::path output, overlay, stats;
  std::vector<ContourFile> contours;  // --contours may be given several times: one solve, several files
  fs::path overlay_on;  // --overlay-on: the image the overlay is drawn on (empty: the input)
  fs::path labelme;     // --labelme: labelme JSON; its imagePath is the input relative to the file's folder
  fs::path coco;        // --coco, one file: COCO JSON of this input alone
  int coco_image_id = 0;  // --coco, folder mode: > 0 when the outcome carries this input's COCO part
};

struct Outcome {
  int status = kOk;
  std::string message;  // error message, or the success summary
  std::string coco;     // folder mode with --coco: this input's COCO JSON (image coco_image_id), merged by main
};
}  // namespace curvesmooth::cli
