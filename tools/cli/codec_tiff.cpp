// TIFF with libtiff, as OpenCV 4.6's TiffDecoder / TiffEncoder (grfmt_tiff.cpp) call it: 8-bit images
// through TIFFReadRGBAStrip / TIFFReadRGBATile (so libtiff converts palette, bilevel, YCbCr, ...), 16, 32
// and 64-bit samples as they are, the first page only. Left to OpenCV: LogLuv, 10/12/14-bit samples and
// separate planes above 8 bits (where OpenCV's result reads memory it never wrote).
#include "native_codecs.hpp"

#include <opencv2/imgproc.hpp>

#include <tiffio.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>

namespace curvesmooth::cli {

namespace {

void quiet_handler(const char*, const char*, va_list) {}  // an error is an empty result, not a line on stderr

void silence_libtiff() {
  static std::once_flag once;
  std::call_once(once, [] {
    TIFFSetErrorHandler(quiet_handler);
    TIFFSetWarningHandler(quiet_handler);
  });
}

// A read-only file in memory; seeking past the end stops at the end, as OpenCV's TiffDecoderBufHelper.
struct MemoryReader {
  const std::vector<unsigned char>& bytes;
  toff_t position = 0;
};

tmsize_t read_bytes(thandle_t handle, void* out, tmsize_t count) {
  auto& file = *static_cast<MemoryReader*>(handle);
  const tmsize_t left = static_cast<tmsize_t>(file.bytes.size() - file.position);
  count = std::min(count, left);
  std::memcpy(out, file.bytes.data() + file.position, static_cast<std::size_t>(count));
  file.position += static_cast<toff_t>(count);
  return count;
}
tmsize_t write_nothing(thandle_t, void*, tmsize_t) { return 0; }
toff_t seek_in(thandle_t handle, toff_t offset, int whence) {
  auto& file = *static_cast<MemoryReader*>(handle);
  const toff_t size = file.bytes.size();
  toff_t position = whence == SEEK_SET ? offset : whence == SEEK_CUR ? file.position + offset : size + offset;
  file.position = std::min(position, size);
  return file.position;
}
toff_t reader_size(thandle_t handle) { return static_cast<MemoryReader*>(handle)->bytes.size(); }
int close_nothing(thandle_t) { return 0; }

// A growing file in memory, as OpenCV's TiffEncoderBufHelper (seeking past the end is allowed).
struct MemoryWriter {
  std::vector<unsigned char>& bytes;
  toff_t position = 0;
};

tmsize_t read_nothing(thandle_t, void*, tmsize_t) { return 0; }
tmsize_t write_bytes(thandle_t handle, void* data, tmsize_t count) {
  auto& file = *static_cast<MemoryWriter*>(handle);
  const std::size_t end = static_cast<std::size_t>(file.position) + static_cast<std::size_t>(count);
  if (file.bytes.size() < end) file.bytes.resize(end);
  std::memcpy(file.bytes.data() + file.position, data, static_cast<std::size_t>(count));
  file.position = end;
  return count;
}
toff_t seek_out(thandle_t handle, toff_t offset, int whence) {
  auto& file = *static_cast<MemoryWriter*>(handle);
  const toff_t size = file.bytes.size();
  file.position = whence == SEEK_SET ? offset : whence == SEEK_CUR ? file.position + offset : size + offset;
  return file.position;
}
toff_t writer_size(thandle_t handle) { return static_cast<MemoryWriter*>(handle)->bytes.size(); }

using TiffHandle = std::unique_ptr<TIFF, decltype(&TIFFClose)>;

// The type OpenCV gives the current directory (TiffDecoder::readHeader); -1 for none, -2 for LogLuv.
int opencv_type(TIFF* tif) {
  uint16_t photometric = 0;
  uint32_t width = 0, height = 0;
  if (!TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &width) || !TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &height) ||
      !TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric))
    return -1;
  const bool gray = photometric == PHOTOMETRIC_MINISWHITE || photometric == PHOTOMETRIC_MINISBLACK;
  uint16_t bpp = 8, samples = gray ? 1 : 3;
  if (!TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &bpp)) bpp = 1;  // bilevel images may leave it out
  TIFFGetField(tif, TIFFTAG_SAMPLESPERPIXEL, &samples);
  if (samples == 3 && photometric == PHOTOMETRIC_LOGLUV) return -2;
  if (bpp > 8 && (photometric > 2 || (samples != 1 && samples != 3 && samples != 4))) bpp = 8;
  uint16_t format = SAMPLEFORMAT_UINT;
  TIFFGetField(tif, TIFFTAG_SAMPLEFORMAT, &format);
  if (samples < 1 || samples > 4) return -1;
  const bool integer = format == SAMPLEFORMAT_UINT || format == SAMPLEFORMAT_INT;
  const int channels = gray ? 1 : samples;
  switch (bpp) {
    case 1:
      if (!integer) return -1;
      return CV_MAKETYPE(format == SAMPLEFORMAT_INT ? CV_8S : CV_8U, channels);
    case 8:
      if (!integer) return -1;
      return CV_MAKETYPE(format == SAMPLEFORMAT_INT ? CV_8S : CV_8U, photometric == PHOTOMETRIC_PALETTE ? 3 : channels);
    case 10: case 12: case 14:
      return -2;
    case 16:
      if (!integer) return -1;
      return CV_MAKETYPE(format == SAMPLEFORMAT_INT ? CV_16S : CV_16U, channels);
    case 32:
      if (format != SAMPLEFORMAT_IEEEFP && format != SAMPLEFORMAT_INT) return -1;
      return CV_MAKETYPE(format == SAMPLEFORMAT_IEEEFP ? CV_32F : CV_32S, samples);
    case 64:
      if (format != SAMPLEFORMAT_IEEEFP) return -1;
      return CV_MAKETYPE(CV_64F, samples);
    default:
      return -1;
  }
}

// 8-bit rows from libtiff's RGBA (bytes R, G, B, A) into BGRA, BGR or gray (OpenCV's icvCvt_* with R and B
// swapped; gray weights 0.299 / 0.587 / 0.114 in 14-bit fixed point).
void rgba_to_image_row(const unsigned char* rgba, unsigned char* out, int width, int channels) {
  for (int x = 0; x < width; ++x, rgba += 4) {
    if (channels == 4) {
      out[4 * x] = rgba[2], out[4 * x + 1] = rgba[1], out[4 * x + 2] = rgba[0], out[4 * x + 3] = rgba[3];
    } else if (channels == 3) {
      out[3 * x] = rgba[2], out[3 * x + 1] = rgba[1], out[3 * x + 2] = rgba[0];
    } else {
      out[x] = static_cast<unsigned char>((rgba[0] * 4899 + rgba[1] * 9617 + rgba[2] * 1868 + (1 << 13)) >> 14);
    }
  }
}

// 16-bit rows: gray as is, RGB(A) to BGR(A), more samples than a gray image wants to gray.
void samples_to_image_row(const std::uint16_t* in, std::uint16_t* out, int width, int samples, int channels) {
  for (int x = 0; x < width; ++x, in += samples) {
    if (channels == 1 && samples == 1) {
      out[x] = in[0];
    } else if (channels == 1) {
      out[x] = static_cast<std::uint16_t>((in[0] * 4899 + in[1] * 9617 + in[2] * 1868 + (1 << 13)) >> 14);
    } else {
      out[channels * x] = in[2], out[channels * x + 1] = in[1], out[channels * x + 2] = in[0];
      if (channels == 4) out[4 * x + 3] = samples == 4 ? in[3] : 0;
    }
  }
}

// OpenCV's fixOrientation: at 8 bits the RGBA reader has already flipped rows, so only transposes remain.
void fix_orientation(cv::Mat& image, uint16_t orientation, bool eight_bit) {
  if (eight_bit) {
    if (orientation == ORIENTATION_RIGHTTOP || orientation == ORIENTATION_LEFTBOT) cv::flip(image, image, -1);
    if (orientation == ORIENTATION_RIGHTTOP || orientation == ORIENTATION_LEFTBOT ||
        orientation == ORIENTATION_LEFTTOP || orientation == ORIENTATION_RIGHTBOT)
      cv::transpose(image, image);
    return;
  }
  switch (orientation) {
    case ORIENTATION_TOPRIGHT: cv::flip(image, image, 1); break;
    case ORIENTATION_BOTRIGHT: cv::flip(image, image, -1); break;
    case ORIENTATION_BOTLEFT: cv::flip(image, image, 0); break;
    case ORIENTATION_LEFTTOP: cv::transpose(image, image); break;
    case ORIENTATION_RIGHTTOP: cv::transpose(image, image), cv::flip(image, image, 1); break;
    case ORIENTATION_RIGHTBOT: cv::transpose(image, image), cv::flip(image, image, -1); break;
    case ORIENTATION_LEFTBOT: cv::transpose(image, image), cv::flip(image, image, 0); break;
    default: break;
  }
}

// TiffDecoder::readData for the types opencv_type gives; false where OpenCV fails (it throws or returns
// false), std::nullopt for separate planes above 8 bits.
std::optional<bool> read_pixels(TIFF* tif, cv::Mat& image) {
  const int depth = image.depth(), channels = image.channels();
  const int width = image.cols, height = image.rows;
  uint16_t photometric = 0;
  if (!TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric)) return false;
  const bool tiled = TIFFIsTiled(tif) != 0;
  const bool gray = photometric == PHOTOMETRIC_MINISWHITE || photometric == PHOTOMETRIC_MINISBLACK;
  uint16_t bpp = 8, samples = gray ? 1 : 3, orientation = ORIENTATION_TOPLEFT, planar = PLANARCONFIG_CONTIG;
  if (!TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &bpp)) bpp = 1;
  TIFFGetField(tif, TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetField(tif, TIFFTAG_ORIENTATION, &orientation);
  TIFFGetField(tif, TIFFTAG_PLANARCONFIG, &planar);
  const int out_bits = static_cast<int>(image.elemSize1() * 8);
  if (out_bits > 8 && planar != PLANARCONFIG_CONTIG) return std::nullopt;
  const bool flip_rows = out_bits == 8 && (orientation == ORIENTATION_BOTRIGHT || orientation == ORIENTATION_RIGHTBOT ||
                                           orientation == ORIENTATION_BOTLEFT || orientation == ORIENTATION_LEFTBOT);
  char message[1024];
  if (out_bits == 8 && !TIFFRGBAImageOK(tif, message)) return false;
  if (out_bits == 8 && channels == 2) return false;  // OpenCV's 8-bit reader makes gray, BGR or BGRA only

  uint32_t tile_width = static_cast<uint32_t>(width), tile_height = 0;
  if (tiled) {
    if (!TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tile_width) || !TIFFGetField(tif, TIFFTAG_TILELENGTH, &tile_height))
      return false;
  } else {
    TIFFGetField(tif, TIFFTAG_ROWSPERSTRIP, &tile_height);
  }
  if (tile_width == 0) tile_width = static_cast<uint32_t>(width);
  if (tile_height == 0 || (!tiled && tile_height == std::numeric_limits<uint32_t>::max()))
    tile_height = static_cast<uint32_t>(height);
  // OpenCV's limits: tiles up to 2^24 a side and under 1 GB.
  if (static_cast<int>(tile_width) <= 0 || tile_width > (1u << 24) || static_cast<int>(tile_height) <= 0 ||
      tile_height > (1u << 24) || samples > 4 || bpp > 64 ||
      static_cast<std::uint64_t>(tile_width) * tile_height * samples * std::max(1, bpp / 8) >= (1ull << 30))
    return false;
  if (out_bits == 8) {
    bpp = 8, samples = 4;  // TIFFReadRGBA* fills 32-bit RGBA
  } else if (out_bits >= 32) {
    if (samples != channels || !TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP)) return false;
  }
  if (bpp != out_bits) return std::nullopt;  // samples to unpack (not reached: opencv_type leaves them)
  const std::size_t row_bytes = (static_cast<std::size_t>(samples) * tile_width * bpp + 7) / 8;
  const std::size_t buffer_size = tile_height * row_bytes;
  std::vector<unsigned char> buffer(buffer_size);

  int tile = 0;
  for (int y = 0; y < height; y += static_cast<int>(tile_height)) {
    const int rows = std::min(static_cast<int>(tile_height), height - y);
    const int image_y = flip_rows ? height - y - rows : y;
    for (int x = 0; x < width; x += static_cast<int>(tile_width), ++tile) {
      const int columns = std::min(static_cast<int>(tile_width), width - x);
      if (out_bits == 8) {
        auto* raster = reinterpret_cast<uint32_t*>(buffer.data());
        const unsigned char* start = buffer.data();
        if (!tiled) {
          if (!TIFFReadRGBAStrip(tif, static_cast<uint32_t>(y), raster)) return false;
        } else {
          if (!TIFFReadRGBATile(tif, static_cast<uint32_t>(x), static_cast<uint32_t>(y), raster)) return false;
          start += (tile_height - rows) * tile_width * 4;  // a tile fills the raster from the bottom up
        }
        for (int i = 0; i < rows; ++i)  // the raster's rows run bottom to top
          rgba_to_image_row(start + i * tile_width * 4, image.ptr(image_y + rows - i - 1, x), columns, channels);
        continue;
      }
      const tmsize_t read = tiled ? TIFFReadEncodedTile(tif, static_cast<uint32_t>(tile), buffer.data(),
                                                        static_cast<tmsize_t>(buffer_size))
                                  : TIFFReadEncodedStrip(tif, static_cast<uint32_t>(tile), buffer.data(),
                                                         static_cast<tmsize_t>(buffer_size));
      if (static_cast<int>(read) < 0) return false;
      if (out_bits == 16) {
        if (channels > 1 && samples != 3 && samples != 4) return false;
        for (int i = 0; i < rows; ++i)
          samples_to_image_row(reinterpret_cast<const std::uint16_t*>(buffer.data() + i * row_bytes),
                               image.ptr<std::uint16_t>(image_y + i, x), columns, samples, channels);
        continue;
      }
      const cv::Mat block(static_cast<int>(tile_height), static_cast<int>(tile_width),
                          CV_MAKETYPE(out_bits == 32 ? (depth == CV_32S ? CV_32S : CV_32F) : CV_64F, samples),
                          buffer.data());
      const cv::Rect part(0, 0, columns, rows);
      cv::Mat target = image(cv::Rect(x, image_y, columns, rows));
      if (samples == 3)
        cv::cvtColor(block(part), target, cv::COLOR_RGB2BGR);  // throws for 32-bit integers, as in OpenCV
      else if (samples == 4)
        cv::cvtColor(block(part), target, cv::COLOR_RGBA2BGRA);
      else
        block(part).copyTo(target);
    }
  }
  fix_orientation(image, orientation, out_bits == 8);
  return true;
}

}  // namespace

std::optional<cv::Mat> decode_tiff(const std::vector<unsigned char>& bytes) {
  silence_libtiff();
  MemoryReader reader{bytes};
  TiffHandle tif(TIFFClientOpen("", "r", &reader, read_bytes, write_nothing, seek_in, close_nothing, reader_size,
                                nullptr, nullptr),
                 TIFFClose);
  if (!tif) return cv::Mat();
  const int type = opencv_type(tif.get());
  if (type == -2) return std::nullopt;
  uint32_t width = 0, height = 0;
  TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &width);
  TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &height);
  if (type < 0 || !size_allowed(static_cast<int>(width), static_cast<int>(height))) return cv::Mat();
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), type);
  try {
    const std::optional<bool> ok = read_pixels(tif.get(), image);
    if (!ok) return std::nullopt;
    if (!*ok) image.release();
  } catch (const cv::Exception&) {
    image.release();
  }
  return image;
}

std::optional<bool> encode_tiff(const cv::Mat& image, std::vector<unsigned char>& bytes) {
  const int depth = image.depth(), channels = image.channels();
  if (image.type() == CV_32FC3) return std::nullopt;  // OpenCV writes it as SGILOG
  if (channels != 1 && channels != 3 && channels != 4) return false;
  int bits = 0, compression = COMPRESSION_LZW;
  uint16_t format = SAMPLEFORMAT_INT;
  switch (depth) {
    case CV_8U: format = SAMPLEFORMAT_UINT, bits = 8; break;
    case CV_8S: bits = 8; break;
    case CV_16U: format = SAMPLEFORMAT_UINT, bits = 16; break;
    case CV_16S: bits = 16; break;
    case CV_32S: bits = 32, compression = COMPRESSION_NONE; break;
    case CV_32F: bits = 32, compression = COMPRESSION_NONE, format = SAMPLEFORMAT_IEEEFP; break;
    case CV_64F: bits = 64, compression = COMPRESSION_NONE, format = SAMPLEFORMAT_IEEEFP; break;
    default: return false;
  }
  silence_libtiff();
  bytes.clear();
  MemoryWriter writer{bytes};
  TiffHandle tif(TIFFClientOpen("", "w", &writer, read_nothing, write_bytes, seek_out, close_nothing, writer_size,
                                nullptr, nullptr),
                 TIFFClose);
  if (!tif) return false;
  // TiffEncoder::writeLibTiff's fields, in its order: LZW with the horizontal predictor up to 16 bits, strips
  // of 8 KB.
  const std::size_t row_bytes = static_cast<std::size_t>(image.cols) * channels * bits / 8;
  const int rows_per_strip = std::max(1, std::min(image.rows, static_cast<int>((1 << 13) / row_bytes)));
  bool ok = TIFFSetField(tif.get(), TIFFTAG_IMAGEWIDTH, image.cols) && TIFFSetField(tif.get(), TIFFTAG_IMAGELENGTH, image.rows) &&
            TIFFSetField(tif.get(), TIFFTAG_BITSPERSAMPLE, bits) && TIFFSetField(tif.get(), TIFFTAG_COMPRESSION, compression) &&
            TIFFSetField(tif.get(), TIFFTAG_PHOTOMETRIC, channels > 1 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK) &&
            TIFFSetField(tif.get(), TIFFTAG_SAMPLESPERPIXEL, channels) &&
            TIFFSetField(tif.get(), TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG) &&
            TIFFSetField(tif.get(), TIFFTAG_ROWSPERSTRIP, rows_per_strip) && TIFFSetField(tif.get(), TIFFTAG_SAMPLEFORMAT, format) &&
            (compression == COMPRESSION_NONE || TIFFSetField(tif.get(), TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL));
  if (!ok) return false;
  // A row buffer, since TIFFWriteScanline changes the data it is given (the predictor).
  cv::Mat row(1, image.cols, image.type());
  for (int y = 0; ok && y < image.rows; ++y) {
    if (channels == 1)
      image.row(y).copyTo(row);
    else
      cv::cvtColor(image.row(y), row, channels == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGRA2RGBA);
    ok = TIFFWriteScanline(tif.get(), row.data, static_cast<uint32_t>(y), 0) == 1;
  }
  ok = ok && TIFFWriteDirectory(tif.get());
  tif.reset();  // flushes
  if (!ok) bytes.clear();
  return ok;
}

}  // namespace curvesmooth::cli
