#pragma once
// Checks of output paths, made before any work so that a run never fails at its last write.
#include <filesystem>
#include <string>

namespace curvesmooth::cli {

namespace fs = std::filesystem;

bool is_lossy_name(const fs::path& path);  // JPEG, WebP, ...: they would blur a 0/255 mask
/// \throw Failure{kBadUsage} when OpenCV has no writer for the name.
void check_image_output(const std::string& option, const fs::path& path);
/// \throw Failure{kBadUsage} for a lossy format.
void check_lossless(const std::string& option, const fs::path& path);
/// \throw Failure{kBadUsage} when the file's folder does not exist.
void check_parent_folder(const std::string& option, const fs::path& path);
/// What would make the final write fail: the name taken by a folder, a symlink loop, or a folder we may not
/// write in. \throw Failure{kFailed}, as the write itself would give.
void check_writable(const std::string& option, const fs::path& path);
/// Whether a and b are one file (through links too), or would be once created.
bool same_file(const fs::path& a, const fs::path& b);
/// Creates the folder (and its parents) unless it exists. \throw Failure{kBadUsage} when it cannot.
void make_folder(const std::string& option, const fs::path& folder);

}  // namespace curvesmooth::cli
