#include <curvesmooth/image_header.hpp>

#include <cctype>
#include <cstdint>
#include <cstring>

namespace curvesmooth {

namespace {

// Bounds-checked reads; each returns false past the end, so a cut header is std::nullopt, never a crash.
class Reader {
 public:
  Reader(const unsigned char* bytes, std::size_t size) : bytes_(bytes), size_(size) {}
  bool has(std::size_t at, std::size_t n) const { return at <= size_ && n <= size_ - at; }
  bool matches(std::size_t at, const char* text) const {
    const std::size_t n = std::strlen(text);
    return has(at, n) && std::memcmp(bytes_ + at, text, n) == 0;
  }
  bool starts_with(const char* text) const { return matches(0, text); }
  // Unsigned integer of n bytes at `at`, big- or little-endian.
  bool get(std::size_t at, std::size_t n, bool big_endian, std::uint64_t& value) const {
    if (!has(at, n)) return false;
    value = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t byte = bytes_[at + (big_endian ? k : n - 1 - k)];
      value = (value << 8) | byte;
    }
    return true;
  }
  unsigned char at(std::size_t k) const { return bytes_[k]; }
  std::size_t size() const { return size_; }

 private:
  const unsigned char* bytes_;
  std::size_t size_;
};

std::optional<HeaderSize> size_of(std::uint64_t width, std::uint64_t height) {
  return HeaderSize{static_cast<long long>(width), static_cast<long long>(height)};
}

// PNG: the IHDR chunk comes first (PNG spec 11.2.2): width and height, 4 bytes big-endian each.
std::optional<HeaderSize> png(const Reader& in) {
  std::uint64_t width = 0, height = 0;
  if (!in.starts_with("\x89PNG\r\n\x1a\n") || !in.matches(12, "IHDR")) return std::nullopt;
  if (!in.get(16, 4, true, width) || !in.get(20, 4, true, height)) return std::nullopt;
  return size_of(width, height);
}

// JPEG: walk the marker segments to the first SOFn (ITU T.81 B.2.2): height then width, 2 bytes each.
std::optional<HeaderSize> jpeg(const Reader& in) {
  if (!in.has(0, 3) || in.at(0) != 0xFF || in.at(1) != 0xD8) return std::nullopt;
  std::size_t at = 2;
  while (in.has(at, 4)) {
    if (in.at(at) != 0xFF) return std::nullopt;
    const unsigned char marker = in.at(at + 1);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length field
      at += 2;
      continue;
    }
    std::uint64_t length = 0;
    if (!in.get(at + 2, 2, true, length) || length < 2) return std::nullopt;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      std::uint64_t height = 0, width = 0;
      if (!in.get(at + 5, 2, true, height) || !in.get(at + 7, 2, true, width)) return std::nullopt;
      return size_of(width, height);
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end of image or scan before any frame
    at += 2 + length;
  }
  return std::nullopt;
}

// TIFF and BigTIFF: tags 256 (ImageWidth) and 257 (ImageLength) of the first IFD, the page OpenCV reads.
std::optional<HeaderSize> tiff(const Reader& in) {
  const bool little = in.starts_with("II"), big = in.starts_with("MM");
  if (!little && !big) return std::nullopt;
  std::uint64_t version = 0;
  if (!in.get(2, 2, big, version) || (version != 42 && version != 43)) return std::nullopt;
  const bool big_tiff = version == 43;
  const std::size_t offset_bytes = big_tiff ? 8 : 4, count_bytes = big_tiff ? 8 : 2, entry_bytes = big_tiff ? 20 : 12;
  std::uint64_t ifd = 0, count = 0;
  if (!in.get(big_tiff ? 8 : 4, offset_bytes, big, ifd) || !in.get(ifd, count_bytes, big, count)) return std::nullopt;
  std::uint64_t width = 0, height = 0;
  bool has_width = false, has_height = false;
  for (std::uint64_t k = 0; k < count && k < 4096; ++k) {
    const std::uint64_t entry = ifd + count_bytes + k * entry_bytes;
    std::uint64_t tag = 0, type = 0, value = 0;
    if (!in.get(entry, 2, big, tag) || !in.get(entry + 2, 2, big, type)) return std::nullopt;
    if (tag != 256 && tag != 257) continue;
    const std::size_t value_bytes = type == 3 ? 2 : type == 4 ? 4 : type == 16 ? 8 : 0;  // SHORT, LONG, LONG8
    if (value_bytes == 0 || !in.get(entry + 4 + (big_tiff ? 8 : 4), value_bytes, big, value)) return std::nullopt;
    (tag == 256 ? width : height) = value;
    (tag == 256 ? has_width : has_height) = true;
  }
  if (!has_width || !has_height) return std::nullopt;
  return size_of(width, height);
}

// BMP: the DIB header after the 14-byte file header; OS/2 core headers (size 12) have 16-bit sizes.
// A negative height means top-down rows.
std::optional<HeaderSize> bmp(const Reader& in) {
  std::uint64_t header = 0, width = 0, height = 0;
  if (!in.starts_with("BM") || !in.get(14, 4, false, header)) return std::nullopt;
  if (header == 12) {
    if (!in.get(18, 2, false, width) || !in.get(20, 2, false, height)) return std::nullopt;
    return size_of(width, height);
  }
  if (!in.get(18, 4, false, width) || !in.get(22, 4, false, height)) return std::nullopt;
  const auto magnitude = [](std::uint64_t v) {
    const std::int64_t s = static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
    return static_cast<std::uint64_t>(s < 0 ? -s : s);
  };
  return size_of(magnitude(width), magnitude(height));
}

// PNM (P1 to P6): "Pn", then width and height in decimal, separated by white space and # comments.
std::optional<HeaderSize> pnm(const Reader& in) {
  if (!in.has(0, 2) || in.at(0) != 'P' || in.at(1) < '1' || in.at(1) > '6') return std::nullopt;
  std::size_t at = 2;
  std::uint64_t numbers[2] = {0, 0};
  for (std::uint64_t& number : numbers) {
    while (at < in.size() && (std::isspace(in.at(at)) || in.at(at) == '#')) {
      if (in.at(at) == '#')
        while (at < in.size() && in.at(at) != '\n') ++at;
      else
        ++at;
    }
    std::size_t digits = 0;
    while (at < in.size() && std::isdigit(in.at(at)) && digits < 18) number = number * 10 + (in.at(at++) - '0'), ++digits;
    // A number ends at white space; at the end of the bytes it may have been cut short.
    if (digits == 0 || digits == 18 || at >= in.size() || !std::isspace(in.at(at))) return std::nullopt;
  }
  return size_of(numbers[0], numbers[1]);
}

// WebP: RIFF container with a VP8 (lossy), VP8L (lossless) or VP8X (extended) first chunk.
std::optional<HeaderSize> webp(const Reader& in) {
  if (!in.starts_with("RIFF") || !in.matches(8, "WEBP")) return std::nullopt;
  std::uint64_t a = 0, b = 0;
  const auto chunk = [&](const char* name) { return in.matches(12, name); };
  if (chunk("VP8 ")) {  // frame header: 3-byte tag, start code, then 14-bit width and height
    if (!in.get(26, 2, false, a) || !in.get(28, 2, false, b)) return std::nullopt;
    return size_of(a & 0x3FFF, b & 0x3FFF);
  }
  if (chunk("VP8L")) {  // signature 0x2F, then 14 bits width - 1 and 14 bits height - 1
    if (!in.get(21, 4, false, a)) return std::nullopt;
    return size_of((a & 0x3FFF) + 1, ((a >> 14) & 0x3FFF) + 1);
  }
  if (chunk("VP8X")) {  // 24-bit canvas width - 1 and height - 1
    if (!in.get(24, 3, false, a) || !in.get(27, 3, false, b)) return std::nullopt;
    return size_of(a + 1, b + 1);
  }
  return std::nullopt;
}

}  // namespace

std::optional<HeaderSize> image_size_from_header(const unsigned char* bytes, std::size_t size) {
  if (bytes == nullptr) return std::nullopt;
  const Reader in(bytes, size);
  for (auto* reader : {png, jpeg, tiff, bmp, pnm, webp})
    if (std::optional<HeaderSize> found = reader(in)) return found;
  return std::nullopt;
}

}  // namespace curvesmooth
