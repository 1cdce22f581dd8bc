// PNG with libpng, as OpenCV 4.6's PngDecoder / PngEncoder (grfmt_png.cpp) call it, so that the pixels and
// the bytes are the same; errors longjmp to an empty result instead of printing.
#include "gray_png.hpp"
#include "native_codecs.hpp"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>

namespace curvesmooth::cli {

namespace {

void quiet_warning(png_structp, png_const_charp) {}
[[noreturn]] void jump_on_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }

struct Reader {
  const std::vector<unsigned char>& bytes;
  std::size_t position = 0;
};

// Like OpenCV's readDataFromBuf: reading past the end is an error, not a short read.
void read_bytes(png_structp png, png_bytep out, png_size_t size) {
  Reader& reader = *static_cast<Reader*>(png_get_io_ptr(png));
  if (reader.position + size > reader.bytes.size()) png_error(png, "PNG input buffer is incomplete");
  std::memcpy(out, reader.bytes.data() + reader.position, size);
  reader.position += size;
}

void write_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto& out = *static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out.insert(out.end(), data, data + size);
}
void flush_nothing(png_structp) {}

struct Header {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0, type = -1;
};

// PngDecoder::readHeader. Apart from the pixels, so that no object with a destructor lives across setjmp.
bool read_header(png_structp png, png_infop info, Reader& reader, Header& header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &reader, read_bytes);
  png_read_info(png, info);
  png_get_IHDR(png, info, &header.width, &header.height, &header.bit_depth, &header.color_type, nullptr, nullptr,
               nullptr);
  if (header.bit_depth > 8 && header.bit_depth != 16) return false;
  // OpenCV's type: palette and RGB with tRNS get alpha; gray with tRNS does not.
  int channels = 1;
  if (header.color_type == PNG_COLOR_TYPE_RGB || header.color_type == PNG_COLOR_TYPE_PALETTE) {
    png_bytep trans = nullptr;
    int transparent = 0;
    png_color_16p trans_values = nullptr;
    png_get_tRNS(png, info, &trans, &transparent, &trans_values);
    channels = transparent > 0 ? 4 : 3;
  } else if (header.color_type == PNG_COLOR_TYPE_GRAY_ALPHA || header.color_type == PNG_COLOR_TYPE_RGB_ALPHA) {
    channels = 4;
  }
  header.type = CV_MAKETYPE(header.bit_depth == 16 ? CV_16U : CV_8U, channels);
  return true;
}

// PngDecoder::readData's transformations, in its order, then the rows.
bool read_pixels(png_structp png, png_infop info, png_infop end, const Header& header, int channels,
                 std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_swap(png);  // 16-bit samples little-endian (OpenCV's 8-bit strip_16 branch never runs here)
  if (channels < 4)
    png_set_strip_alpha(png);
  else
    png_set_tRNS_to_alpha(png);
  if (header.color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((header.color_type & PNG_COLOR_MASK_COLOR) == 0 && header.bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((header.color_type & PNG_COLOR_MASK_COLOR) && channels > 1)
    png_set_bgr(png);
  else if (channels > 1)
    png_set_gray_to_rgb(png);
  else
    png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows.data());
  png_read_end(png, end);  // a missing or broken IEND makes OpenCV fail too
  return true;
}

bool write_png(png_structp png, png_infop info, const cv::Mat& image, std::vector<unsigned char>& bytes,
               std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &bytes, write_bytes, flush_nothing);
  // PngEncoder's defaults: tuned for speed, run-length strategy.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  const int channels = image.channels();
  png_set_IHDR(png, info, image.cols, image.rows, image.depth() == CV_8U ? 8 : 16,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_bgr(png);
  png_set_swap(png);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  return true;
}

}  // namespace

std::optional<cv::Mat> decode_png(const std::vector<unsigned char>& bytes) {
  if (std::optional<cv::Mat> gray = decode_gray_png(bytes)) return gray;  // masks and label images, fast
  return decode_png_by_libpng(bytes);
}

cv::Mat decode_png_by_libpng(const std::vector<unsigned char>& bytes) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, jump_on_error, quiet_warning);
  if (!png) return cv::Mat();
  png_infop info = png_create_info_struct(png);
  png_infop end = png_create_info_struct(png);
  Reader reader{bytes};
  Header header;
  cv::Mat image;
  if (info && end && read_header(png, info, reader, header) && size_allowed(header.width, header.height)) {
    image.create(static_cast<int>(header.height), static_cast<int>(header.width), header.type);
    std::vector<png_bytep> rows(header.height);
    for (int y = 0; y < image.rows; ++y) rows[y] = image.ptr(y);
    if (!read_pixels(png, info, end, header, image.channels(), rows)) image.release();
  }
  png_destroy_read_struct(&png, &info, &end);
  return image;
}

bool encode_png(const cv::Mat& image, std::vector<unsigned char>& bytes) {
  if (image.depth() != CV_8U && image.depth() != CV_16U) return false;
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, jump_on_error, quiet_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(image.rows);
  for (int y = 0; y < image.rows; ++y) rows[y] = const_cast<png_bytep>(image.ptr(y));
  bytes.clear();
  const bool ok = info && write_png(png, info, image, bytes, rows);
  png_destroy_write_struct(&png, &info);
  if (!ok) bytes.clear();
  return ok;
}

}  // namespace curvesmooth::cli
