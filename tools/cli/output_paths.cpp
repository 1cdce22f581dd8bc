#include "output_paths.hpp"

#include "image_codecs.hpp"
#include "messages.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iterator>

namespace curvesmooth::cli {

// Lossy codecs would turn a 0/255 mask into many grey levels (JPEG's 16 around every edge).
bool is_lossy_name(const fs::path& path) {
  static const char* const kLossy[] = {".jpg", ".jpeg", ".jpe", ".jp2", ".webp", ".hdr", ".pic", ".avif"};
  const std::string extension = lower(path.extension().string());
  return std::any_of(std::begin(kLossy), std::end(kLossy), [&](const char* e) { return extension == e; });
}

void check_image_output(const std::string& option, const fs::path& path) {
  require(!path.filename().empty(), option + " " + path.string() + ": needs a file name");
  bool known = false;
  try {
    known = have_image_writer(path.string());
  } catch (const CodecPluginMissing& e) {
    throw Failure{kBadInput, option + " " + path.string() + ": " + e.what()};
  }
  require(known, option + " " + path.string() + ": unknown image type (use .png, .tif, .bmp, ...)");
}

void check_lossless(const std::string& option, const fs::path& path) {
  require(!is_lossy_name(path), option + " " + path.string() + ": " + lower(path.extension().string()) +
                                    " is lossy and would blur the mask (use .png or .tif)");
}

void check_parent_folder(const std::string& option, const fs::path& path) {
  std::error_code error;
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  require(fs::is_directory(parent, error),
          option + " " + path.string() + ": folder " + parent.string() + " does not exist");
}

// What would make the final write fail, found before any work: the name taken by a folder, a
// symlink loop, or a folder we may not write in. Exit 4, as the write itself would give.
void check_writable(const std::string& option, const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory)
    throw Failure{kFailed, option + " " + path.string() + ": cannot write: " + error.message()};
  if (fs::is_directory(status))
    throw Failure{kFailed, option + " " + path.string() + ": cannot write: is a folder"};
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (::access(parent.c_str(), W_OK) != 0)
    throw Failure{kFailed, option + " " + path.string() + ": cannot write in " + parent.string() + ": " +
                               std::strerror(errno)};
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

void make_folder(const std::string& option, const fs::path& folder) {
  std::error_code error;
  if (fs::is_directory(folder, error)) return;
  fs::create_directories(folder, error);
  require(!error, option + " " + folder.string() + ": cannot create the folder: " + error.message());
}
}  // namespace curvesmooth::cli
