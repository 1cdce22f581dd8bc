#include "read_image.hpp"

#include "image_codecs.hpp"
#include "messages.hpp"

#include <curvesmooth/image_header.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace curvesmooth::cli {

namespace fs = std::filesystem;

// Refuses an image over the pixel budget, naming its size and the flag (issue 18: a 874 KB PNG of
// 30000^2 pixels took 103 s and 11.2 GB).
void check_pixel_budget(const std::string& name, long long width, long long height, long long max_pixels) {
  if (width > 0 && height > 0 && width > max_pixels / height)
    throw Failure{kBadInput, name + ": " + std::to_string(width) + " x " + std::to_string(height) +
                                 " pixels is over the pixel budget of " + std::to_string(max_pixels) +
                                 " (raise it with --max-pixels)"};
}

cv::Mat read_image(const std::string& name, long long max_pixels) {
  std::error_code error;
  const fs::file_status status = fs::status(name, error);
  // fs::status reports a symlink loop or a forbidden folder as an error, not as "not found".
  if (error && error != std::errc::no_such_file_or_directory)
    throw Failure{kBadInput, name + ": cannot read: " + error.message()};
  if (!fs::exists(status)) throw Failure{kBadInput, name + ": no such file"};
  if (fs::is_directory(status)) throw Failure{kBadInput, name + ": is a folder, not an image"};
  std::ifstream in(name, std::ios::binary);
  if (!in) throw Failure{kBadInput, name + ": cannot read: " + std::strerror(errno)};
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Failure{kBadInput, name + ": cannot read: " + std::strerror(errno)};
  if (bytes.empty()) throw Failure{kBadInput, name + ": not an image (empty file)"};
  // From the header, before decoding; formats we cannot read the size of are checked after it.
  if (const auto size = curvesmooth::image_size_from_header(bytes.data(), bytes.size()))
    check_pixel_budget(name, size->width, size->height, max_pixels);
  cv::Mat image;
  std::string plugin_error;
  {
    // Codecs (libpng, libtiff) print their own complaints on stderr; hide them, so that each error
    // stays one line of ours. Holding the output lock keeps other threads' lines from being hidden.
    const std::lock_guard<std::mutex> lock(output_mutex);
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    try {
      image = decode_image(bytes);
    } catch (const cv::Exception&) {
      image.release();
    } catch (const CodecPluginMissing& e) {
      plugin_error = e.what();
    }
    std::fflush(stderr);
    if (saved >= 0 && null >= 0) ::dup2(saved, STDERR_FILENO);
    if (saved >= 0) ::close(saved);
    if (null >= 0) ::close(null);
  }
  if (!plugin_error.empty()) throw Failure{kBadInput, name + ": " + plugin_error};
  if (image.empty()) throw Failure{kBadInput, name + ": not an image"};
  check_pixel_budget(name, image.cols, image.rows, max_pixels);
  return image;
}
}  // namespace curvesmooth::cli
