#pragma once
#include <cstddef>
#include <optional>

namespace curvesmooth {

/// An image's size as its file header states it (64-bit: a header may claim anything).
struct HeaderSize {
  long long width = 0;
  long long height = 0;
};

/// Width and height read from the header of a PNG, JPEG, TIFF (and BigTIFF), BMP, PNM or WebP file,
/// without decoding it, so that a decompression bomb can be refused before it costs memory
/// (OpenCV 4.6 has no public header-only call). `bytes` is the file's start (or all of it).
/// \return std::nullopt for another format or a header cut short; the caller then decodes and checks.
std::optional<HeaderSize> image_size_from_header(const unsigned char* bytes, std::size_t size);

}  // namespace curvesmooth
