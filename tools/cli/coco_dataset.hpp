#pragma once
#include <string>
#include <vector>

namespace curvesmooth::cli {

/// One COCO file from the per-input COCO files of folder mode (each with one image, as result_to_coco writes
/// them): their images and annotations in the given order, annotation ids renumbered from 1, the first part's
/// categories. Empty parts (inputs that failed) are left out.
std::string merge_coco(const std::vector<std::string>& parts);

}  // namespace curvesmooth::cli
