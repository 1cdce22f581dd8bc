#pragma once
#include "job.hpp"

#include <string>
#include <vector>

namespace curvesmooth::cli {

bool is_image_name(const fs::path& path);  // by extension, as folder mode takes files without --glob
std::string contour_extension(curvesmooth::ContourFormat format);  // ".json", ".svg", ".geojson"

// What folder mode takes: --glob, --recursive; the entries it passes over are listed (issue 17).
struct FolderScan {
  std::string glob;        // fnmatch pattern on the file name; empty: any image name
  bool recursive = false;  // walk subfolders too; outputs mirror them
};

/// Folder mode's output folders, as given on the command line (empty: not written), and --overlay-on's
/// folder of images (the overlay of IN/a/b.png is drawn on OVERLAY_ON/a/b.png).
struct FolderOutputs {
  std::string output, overlay, contours, stats, labelme, overlay_on;
};

/// Folder mode: the images in `input` (hidden entries skipped), sorted by relative path, each with its
/// outputs in the given folders (created if missing), named by the input's stem. Each skipped entry is one
/// note line (not with --quiet). With `coco`, job k carries coco_image_id k + 1. \throw Failure for an
/// unreadable or empty folder, or an output folder that is the input.
std::vector<Job> folder_jobs(const std::string& input, const FolderOutputs& outputs, bool coco,
                             const Settings& settings, const FolderScan& scan);

}  // namespace curvesmooth::cli
