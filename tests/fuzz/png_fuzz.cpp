// libFuzzer target: the CLI's PNG decoder (tools/cli/gray_png.cpp, then libpng in codec_png.cpp) on any bytes. Each input is
// decoded as it is and again with every chunk's CRC made right (so that mutations reach the stream and the rows):
// a crash or a sanitizer report is a finding, and so is a grey PNG the fast path reads differently from libpng.
#include "gray_png.hpp"
#include "native_codecs.hpp"

#include <zlib.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// The bytes with each complete chunk's CRC recomputed (a file that is not a PNG is left as it is).
std::vector<unsigned char> with_crcs_fixed(std::vector<unsigned char> bytes) {
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
                                 (std::uint32_t{bytes[at + 2]} << 8) | bytes[at + 3];
    if (length > bytes.size() - at - 12) break;
    const unsigned long crc = crc32(crc32(0, nullptr, 0), bytes.data() + at + 4, length + 4);
    for (int k = 0; k < 4; ++k) bytes[at + 8 + length + k] = static_cast<unsigned char>(crc >> (24 - 8 * k));
    at += 12 + length;
  }
  return bytes;
}

// Whatever the bytes, no crash; where the fast path reads an image, libpng reads the same one.
void check(const std::vector<unsigned char>& bytes) {
  const std::optional<cv::Mat> fast = curvesmooth::cli::decode_gray_png(bytes);
  const cv::Mat image = curvesmooth::cli::decode_png(bytes).value_or(cv::Mat());  // what the CLI reads
  if (!fast) return;
  const cv::Mat reference = curvesmooth::cli::decode_png_by_libpng(bytes);
  if (reference.empty() || fast->size() != reference.size() || fast->type() != reference.type() ||
      cv::norm(*fast, reference, cv::NORM_INF) != 0 || cv::norm(image, reference, cv::NORM_INF) != 0)
    std::abort();
}

}  // namespace

// At most 4 M pixels: a 16-byte header may claim a gigapixel, which both decoders would allocate before failing.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4194304", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<unsigned char> bytes(data, data + size);
  check(bytes);
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) check(with_crcs_fixed(bytes));
  return 0;
}
