// The masks and label images a user gives are 8- or 16-bit grey PNGs, and their pixels compress some hundred times:
// zlib's inflate then takes most of the read (40 of 45 ms at 4096 px), where libdeflate's takes 3. This decoder
// reads that one variant, non-interlaced grey of 8 or 16 bits, with libdeflate and unfilters the rows itself; it
// declines (std::nullopt) anything else and anything irregular, which libpng then reads or refuses as before.
// One difference is left: deflate's reserved codes (lengths 286 and 287, distances 30 and 31), which zlib refuses
// and libdeflate reads, in a stream whose Adler-32 matches what libdeflate made of them; no encoder writes them,
// and a damaged file fails the checksum (found by a review with crafted files, BENCHMARKS.md session 27).
#include "gray_png.hpp"

#include "native_codecs.hpp"

#include <libdeflate.h>
#include <png.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace curvesmooth::cli {

namespace {

std::uint32_t big_endian(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

bool is_type(const unsigned char* chunk, const char* type) { return std::memcmp(chunk + 4, type, 4) == 0; }

// A chunk type is four ASCII letters; libpng refuses the file at any other (png_check_chunk_name).
bool is_chunk_name(const unsigned char* chunk) {
  for (int k = 4; k < 8; ++k)
    if (!((chunk[k] >= 'A' && chunk[k] <= 'Z') || (chunk[k] >= 'a' && chunk[k] <= 'z'))) return false;
  return true;
}

// A chunk whose type's first letter is upper case is critical: a decoder must understand it (PNG, section 5.4).
bool is_critical(const unsigned char* chunk) { return (chunk[4] & 0x20) == 0; }

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// Sub's running sum, out[i] = in[i] + out[i - bpp] (mod 256), 16 bytes at a time: a prefix sum in the register by
// shifted adds, plus the block before's last pixel. The plain loop carries one byte to the next and took 7 ms of a
// 4096 px mask.
void add_left(const unsigned char* in, unsigned char* out, std::size_t length, std::size_t bpp) {
  std::size_t i = 0;
#if defined(__SSE2__)
  if (bpp == 1 || bpp == 2) {
    __m128i carry = _mm_setzero_si128();  // the last pixel so far, in the lanes its bytes sum into
    for (; i + 16 <= length; i += 16) {
      __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
      if (bpp == 1) v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
      v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
      v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
      v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
      v = _mm_add_epi8(v, carry);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), v);
      carry = bpp == 1 ? _mm_set1_epi8(static_cast<char>(out[i + 15]))
                       : _mm_set1_epi16(static_cast<short>(out[i + 14] | (out[i + 15] << 8)));
    }
  }
#endif
  for (; i < length; ++i) out[i] = static_cast<unsigned char>(in[i] + (i >= bpp ? out[i - bpp] : 0));
}

// One row back from its filter (PNG, section 9): `in` filtered, `out` the row, `prior` the row above, unfiltered
// (zeros for the first). bpp: bytes per pixel, the distance the filters look left. False for an unknown filter type.
bool unfilter(int type, const unsigned char* in, unsigned char* out, const unsigned char* prior, std::size_t length,
              std::size_t bpp) {
  switch (type) {
    case 0:
      std::memcpy(out, in, length);
      return true;
    case 1:
      add_left(in, out, length, bpp);
      return true;
    case 2:
      for (std::size_t i = 0; i < length; ++i) out[i] = static_cast<unsigned char>(in[i] + prior[i]);
      return true;
    case 3:
      for (std::size_t i = 0; i < length; ++i) {
        const int left = i >= bpp ? out[i - bpp] : 0;
        out[i] = static_cast<unsigned char>(in[i] + ((left + prior[i]) >> 1));
      }
      return true;
    case 4:
      for (std::size_t i = 0; i < length; ++i) {
        const int left = i >= bpp ? out[i - bpp] : 0, corner = i >= bpp ? prior[i - bpp] : 0;
        out[i] = static_cast<unsigned char>(in[i] + paeth(left, prior[i], corner));
      }
      return true;
    default:
      return false;
  }
}

struct FreeDecompressor {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

}  // namespace

std::optional<cv::Mat> decode_gray_png(const std::vector<unsigned char>& bytes) {
  const unsigned char* data = bytes.data();
  const std::size_t size = bytes.size();
  // Signature, then IHDR first: 8 + 4 + 4 + 13 + 4 bytes.
  if (size < 33 || std::memcmp(data, "\x89PNG\r\n\x1a\n", 8) != 0) return std::nullopt;
  std::uint32_t width = 0, height = 0;
  int depth = 0;
  std::vector<unsigned char> joined;  // the IDAT chunks' data, when there are several
  const unsigned char* stream = nullptr;
  std::size_t stream_size = 0;
  bool seen_header = false, seen_data = false, data_ended = false, seen_end = false;
  for (std::size_t at = 8; !seen_end;) {
    if (size - at < 12) return std::nullopt;
    const unsigned char* chunk = data + at;
    const std::uint32_t length = big_endian(chunk);
    if (length > 0x7fffffffu || size - at - 12 < length || !is_chunk_name(chunk)) return std::nullopt;
    const unsigned char* body = chunk + 8;
    // libpng stops at a critical chunk's CRC error and drops an ancillary one's: only the critical ones are checked.
    if (is_critical(chunk) && crc32(crc32(0, nullptr, 0), chunk + 4, length + 4) != big_endian(body + length))
      return std::nullopt;
    if (!seen_header) {
      if (!is_type(chunk, "IHDR") || length != 13) return std::nullopt;
      width = big_endian(body);
      height = big_endian(body + 4);
      depth = body[8];
      // Grey (colour type 0), compression and filter method 0, no interlace.
      if ((depth != 8 && depth != 16) || body[9] != 0 || body[10] != 0 || body[11] != 0 || body[12] != 0)
        return std::nullopt;
      // OpenCV's size limits, and libpng's own (a million pixels a side by default), which is stricter.
      if (!size_allowed(width, height) || width > PNG_USER_WIDTH_MAX || height > PNG_USER_HEIGHT_MAX)
        return std::nullopt;
      seen_header = true;
    } else if (is_type(chunk, "IDAT")) {
      if (data_ended) return std::nullopt;  // the image data is one run of IDAT chunks
      if (!seen_data) {
        stream = body, stream_size = length;
      } else {
        if (joined.empty()) joined.assign(stream, stream + stream_size);
        joined.insert(joined.end(), body, body + length);
        stream = joined.data(), stream_size = joined.size();
      }
      seen_data = true;
    } else if (is_type(chunk, "IEND")) {
      seen_end = true;
    } else if (is_critical(chunk)) {
      return std::nullopt;  // a PLTE or a chunk this decoder does not know
    } else if (seen_data) {
      data_ended = true;
    }
    at += 12 + static_cast<std::size_t>(length);
  }
  if (!seen_data || stream_size < 2) return std::nullopt;

  const std::size_t bpp = depth / 8, row_bytes = static_cast<std::size_t>(width) * bpp, stride = 1 + row_bytes;
  const std::size_t raw_size = stride * height;
  // zlib inflates within the window the stream's header declares and refuses a match that reaches farther back;
  // libdeflate never checks. A window smaller than the image (below the 32 KB most encoders declare; libpng
  // declares less for small images) goes to libpng.
  const int window_log = (stream[0] >> 4) + 8;
  if (window_log > 15 || (window_log < 15 && raw_size > (std::size_t{1} << window_log))) return std::nullopt;
  const std::unique_ptr<unsigned char[]> raw(new unsigned char[raw_size]);  // every byte written by the inflate
  const std::unique_ptr<libdeflate_decompressor, FreeDecompressor> inflater(libdeflate_alloc_decompressor());
  if (!inflater) return std::nullopt;
  // Exactly the image's bytes, its Adler-32 checked; more data, less or a bad stream goes to libpng.
  if (libdeflate_zlib_decompress(inflater.get(), stream, stream_size, raw.get(), raw_size, nullptr) != LIBDEFLATE_SUCCESS)
    return std::nullopt;
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), depth == 8 ? CV_8UC1 : CV_16UC1);
  // 8 bits: each row unfiltered straight into the image, the row above read back from it. 16 bits: into two rows
  // of big-endian samples in turn, then swapped into the machine's order, as png_set_swap gives OpenCV.
  std::vector<unsigned char> zeros(row_bytes, 0), wide(depth == 16 ? 2 * row_bytes : 0);
  const unsigned char* prior = zeros.data();
  for (std::uint32_t y = 0; y < height; ++y) {
    const unsigned char* in = raw.get() + y * stride;
    unsigned char* out = depth == 8 ? image.ptr(static_cast<int>(y)) : wide.data() + (y % 2) * row_bytes;
    if (!unfilter(in[0], in + 1, out, prior, row_bytes, bpp)) return std::nullopt;
    if (depth == 16) {
      std::uint16_t* samples = image.ptr<std::uint16_t>(static_cast<int>(y));
      for (std::uint32_t x = 0; x < width; ++x) samples[x] = static_cast<std::uint16_t>((out[2 * x] << 8) | out[2 * x + 1]);
    }
    prior = out;
  }
  return image;
}

}  // namespace curvesmooth::cli
