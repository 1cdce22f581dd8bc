// The CLI's image codecs (tools/cli/image_codecs.hpp) against OpenCV's, which they replace (issue 15): every
// decoded image equals cv::imdecode(bytes, IMREAD_UNCHANGED) in type, size and every byte, also on truncated
// and corrupted files, without a line on stderr; PNG, TIFF and JPEG encode to cv::imencode's very bytes.
#include "gray_png.hpp"
#include "image_codecs.hpp"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <png.h>
#include <tiffio.h>
#include <zlib.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using curvesmooth::cli::decode_image;
using curvesmooth::cli::encode_image;
using curvesmooth::cli::have_image_writer;
using Bytes = std::vector<unsigned char>;

// The plugin is not next to this executable: point at the built one.
const bool kPluginPath = setenv("CURVESMOOTH_CODECS_PLUGIN", CURVESMOOTH_CODECS_PLUGIN_PATH, 1) == 0;

// Type, size and every byte (NaNs included) equal; two empty Mats are equal.
bool same_image(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  if (a.type() != b.type() || a.size() != b.size()) return false;
  const std::size_t row_bytes = a.cols * a.elemSize();
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), row_bytes) != 0) return false;
  return true;
}

// A scratch file of this process (ctest runs the test cases in parallel processes).
std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("image_codecs_test." + std::to_string(::getpid()) + "." + name);
}

// What `work` prints on stderr (the file descriptor, so that C libraries' output counts too).
template <class Work>
std::uintmax_t stderr_bytes(Work&& work) {
  std::fflush(stderr);
  const std::filesystem::path log = scratch("stderr");
  std::FILE* file = std::fopen(log.c_str(), "w");
  const int saved = ::dup(STDERR_FILENO);
  ::dup2(::fileno(file), STDERR_FILENO);
  work();
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  std::fclose(file);
  const std::uintmax_t bytes = std::filesystem::file_size(log);
  std::filesystem::remove(log);
  return bytes;
}

// The reference, its complaints on stderr hidden.
cv::Mat opencv_decode(const Bytes& bytes) {
  cv::Mat image;
  stderr_bytes([&] {
    try {
      image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      image.release();  // the CLI took an exception for "not an image"
    }
  });
  return image;
}

// decode_image, which must print nothing.
cv::Mat quiet_decode(const Bytes& bytes) {
  cv::Mat image;
  CHECK(stderr_bytes([&] { image = decode_image(bytes); }) == 0);
  return image;
}

// decode_image, and for the formats decoded here (not by OpenCV in the plugin, which prints as it always
// did, hidden by read_image.cpp) no line on stderr.
cv::Mat checked_decode(const Bytes& bytes, bool native) {
  if (native) return quiet_decode(bytes);
  cv::Mat image;
  stderr_bytes([&] { image = decode_image(bytes); });
  return image;
}

// The file, its prefixes at every 1/16 of its length and 24 copies with a random byte changed: each
// decodes as OpenCV decodes it.
void check_decodes_as_opencv(const std::string& name, const Bytes& bytes, bool native = true) {
  INFO(name);
  const cv::Mat expected = opencv_decode(bytes);
  REQUIRE(!expected.empty());
  CHECK(same_image(checked_decode(bytes, native), expected));
  for (int k = 1; k < 16; ++k) {
    const Bytes prefix(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() * k / 16));
    INFO("prefix " << k << "/16");
    CHECK(same_image(checked_decode(prefix, native), opencv_decode(prefix)));
  }
  cv::RNG rng(static_cast<std::uint64_t>(bytes.size()));
  for (int k = 0; k < 24; ++k) {
    Bytes changed = bytes;
    const std::size_t at = rng.uniform(0, static_cast<int>(bytes.size()));
    changed[at] = static_cast<unsigned char>(changed[at] ^ (1 + rng.uniform(0, 255)));
    INFO("byte " << at << " changed");
    CHECK(same_image(checked_decode(changed, native), opencv_decode(changed)));
  }
}

cv::Mat random_image(int rows, int cols, int type, std::uint64_t seed) {
  cv::Mat image(rows, cols, type);
  cv::RNG rng(seed);
  if (CV_MAT_DEPTH(type) == CV_32F || CV_MAT_DEPTH(type) == CV_64F)
    rng.fill(image, cv::RNG::UNIFORM, -1e3, 1e3);
  else
    rng.fill(image, cv::RNG::UNIFORM, -1e9, 1e9);  // saturates to the whole range of every integer depth
  return image;
}

Bytes random_bytes(std::size_t count, std::uint64_t seed) {
  Bytes bytes(count);
  cv::RNG rng(seed);
  for (unsigned char& b : bytes) b = static_cast<unsigned char>(rng.uniform(0, 256));
  return bytes;
}

// A PNG written with libpng itself, for the variants cv::imencode never writes.
struct PngVariant {
  std::string name;
  int bit_depth;
  int color_type;
  bool transparency = false;  // a tRNS chunk
  bool interlaced = false;
};

void append(png_structp png, png_bytep data, png_size_t size) {
  auto& out = *static_cast<Bytes*>(png_get_io_ptr(png));
  out.insert(out.end(), data, data + size);
}

Bytes png_file(const PngVariant& variant, int width, int height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  Bytes out;
  const int channels = variant.color_type == PNG_COLOR_TYPE_RGB         ? 3
                       : variant.color_type == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                       : variant.color_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                                         : 1;
  const std::size_t row_bytes = (static_cast<std::size_t>(width) * channels * variant.bit_depth + 7) / 8;
  Bytes pixels = random_bytes(row_bytes * height, static_cast<std::uint64_t>(variant.bit_depth * 97 + variant.color_type));
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = pixels.data() + y * row_bytes;
  png_set_write_fn(png, &out, append, nullptr);
  png_set_IHDR(png, info, width, height, variant.bit_depth, variant.color_type,
               variant.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(1u << (variant.color_type == PNG_COLOR_TYPE_PALETTE ? variant.bit_depth : 0));
  const Bytes colours = random_bytes(palette.size() * 4, 7);
  for (std::size_t k = 0; k < palette.size(); ++k) palette[k] = {colours[4 * k], colours[4 * k + 1], colours[4 * k + 2]};
  std::vector<png_byte> alpha(palette.size());
  for (std::size_t k = 0; k < alpha.size(); ++k) alpha[k] = colours[4 * k + 3];
  if (variant.color_type == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (variant.transparency) {
    png_color_16 key{};
    key.gray = 1, key.red = 2, key.green = 3, key.blue = 4;
    if (variant.color_type == PNG_COLOR_TYPE_PALETTE)
      png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()), nullptr);
    else
      png_set_tRNS(png, info, nullptr, 0, &key);
  }
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

Bytes read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A TIFF written with libtiff itself: random samples of `bits` bits, `pages` directories.
struct TiffVariant {
  std::string name;
  int bits;
  int samples;
  int format = SAMPLEFORMAT_UINT;
  int compression = COMPRESSION_NONE;
  bool tiled = false;
  int pages = 1;
  int photometric = -1;  // -1: gray for 1 sample, RGB for more
  int orientation = ORIENTATION_TOPLEFT;  // OpenCV applies it to TIFF, also with IMREAD_UNCHANGED
};

Bytes tiff_file(const TiffVariant& variant, int width, int height) {
  const std::filesystem::path path = scratch("tif");
  TIFF* tif = TIFFOpen(path.c_str(), "w");
  REQUIRE(tif != nullptr);
  const int photometric = variant.photometric >= 0 ? variant.photometric
                          : variant.samples == 1   ? PHOTOMETRIC_MINISBLACK
                                                   : PHOTOMETRIC_RGB;
  for (int page = 0; page < variant.pages; ++page) {
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, width);
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, height);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, variant.bits);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, variant.samples);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, variant.format);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, photometric);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, variant.compression);
    TIFFSetField(tif, TIFFTAG_ORIENTATION, variant.orientation);
    if (variant.samples == 2 || variant.samples == 4) {
      const uint16_t extra = EXTRASAMPLE_UNASSALPHA;
      TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, &extra);
    }
    if (photometric == PHOTOMETRIC_PALETTE) {
      const int entries = 1 << variant.bits;
      std::vector<uint16_t> red(entries), green(entries), blue(entries);
      const Bytes colours = random_bytes(entries * 3, 11);
      for (int k = 0; k < entries; ++k)
        red[k] = colours[3 * k] * 257, green[k] = colours[3 * k + 1] * 257, blue[k] = colours[3 * k + 2] * 257;
      TIFFSetField(tif, TIFFTAG_COLORMAP, red.data(), green.data(), blue.data());
    }
    const std::uint64_t seed = static_cast<std::uint64_t>(variant.bits * 131 + variant.samples * 7 + page);
    if (variant.tiled) {
      TIFFSetField(tif, TIFFTAG_TILEWIDTH, 16);
      TIFFSetField(tif, TIFFTAG_TILELENGTH, 16);
      const tmsize_t tile_bytes = TIFFTileSize(tif);
      for (uint32_t y = 0; y < static_cast<uint32_t>(height); y += 16)
        for (uint32_t x = 0; x < static_cast<uint32_t>(width); x += 16) {
          Bytes tile = random_bytes(static_cast<std::size_t>(tile_bytes), seed + x * 1000 + y);
          REQUIRE(TIFFWriteTile(tif, tile.data(), x, y, 0, 0) >= 0);
        }
    } else {
      TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, 5);
      const tmsize_t row_bytes = TIFFScanlineSize(tif);
      for (int y = 0; y < height; ++y) {
        Bytes row = random_bytes(static_cast<std::size_t>(row_bytes), seed * 1000 + y);
        if (variant.format == SAMPLEFORMAT_IEEEFP && variant.bits == 32)  // finite floats: NaN bits vary
          for (std::size_t k = 0; k + 3 < row.size(); k += 4) row[k + 3] &= 0x3f;
        if (variant.format == SAMPLEFORMAT_IEEEFP && variant.bits == 64)
          for (std::size_t k = 0; k + 7 < row.size(); k += 8) row[k + 7] &= 0x3f;
        REQUIRE(TIFFWriteScanline(tif, row.data(), y, 0) == 1);
      }
    }
    TIFFWriteDirectory(tif);
  }
  TIFFClose(tif);
  const Bytes bytes = read_file(path);
  std::filesystem::remove(path);
  return bytes;
}

}  // namespace

TEST_CASE("decode_image reads every PNG variant as cv::imdecode does", "[codecs][png]") {
  const std::vector<PngVariant> variants = {
      {"gray 1-bit", 1, PNG_COLOR_TYPE_GRAY},
      {"gray 2-bit", 2, PNG_COLOR_TYPE_GRAY},
      {"gray 4-bit", 4, PNG_COLOR_TYPE_GRAY},
      {"gray 8-bit", 8, PNG_COLOR_TYPE_GRAY},
      {"gray 16-bit", 16, PNG_COLOR_TYPE_GRAY},
      {"gray 8-bit with tRNS", 8, PNG_COLOR_TYPE_GRAY, true},
      {"gray 2-bit with tRNS", 2, PNG_COLOR_TYPE_GRAY, true},
      {"gray and alpha 8-bit", 8, PNG_COLOR_TYPE_GRAY_ALPHA},
      {"gray and alpha 16-bit", 16, PNG_COLOR_TYPE_GRAY_ALPHA},
      {"RGB 8-bit", 8, PNG_COLOR_TYPE_RGB},
      {"RGB 16-bit", 16, PNG_COLOR_TYPE_RGB},
      {"RGB 8-bit with tRNS", 8, PNG_COLOR_TYPE_RGB, true},
      {"RGB 16-bit with tRNS", 16, PNG_COLOR_TYPE_RGB, true},
      {"RGBA 8-bit", 8, PNG_COLOR_TYPE_RGB_ALPHA},
      {"RGBA 16-bit", 16, PNG_COLOR_TYPE_RGB_ALPHA},
      {"palette 1-bit", 1, PNG_COLOR_TYPE_PALETTE},
      {"palette 2-bit", 2, PNG_COLOR_TYPE_PALETTE},
      {"palette 4-bit", 4, PNG_COLOR_TYPE_PALETTE},
      {"palette 8-bit", 8, PNG_COLOR_TYPE_PALETTE},
      {"palette 4-bit with tRNS", 4, PNG_COLOR_TYPE_PALETTE, true},
      {"palette 8-bit with tRNS", 8, PNG_COLOR_TYPE_PALETTE, true},
      {"RGB 8-bit interlaced", 8, PNG_COLOR_TYPE_RGB, false, true},
      {"gray 16-bit interlaced", 16, PNG_COLOR_TYPE_GRAY, false, true},
  };
  for (const PngVariant& variant : variants) check_decodes_as_opencv("PNG " + variant.name, png_file(variant, 37, 23));
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
    Bytes bytes;
    cv::imencode(".png", random_image(29, 41, type, 5), bytes);
    check_decodes_as_opencv("PNG by OpenCV of type " + std::to_string(type), bytes);
  }
}

namespace {

// A grey PNG as libpng writes it with these choices: the row filters, the IDAT chunks' size (the compression
// buffer), and ancillary chunks before and after the image data.
struct GrayPng {
  int bit_depth = 8;
  int filters = PNG_ALL_FILTERS;
  std::size_t idat_bytes = 8192;
  bool ancillary = false;  // gAMA, sBIT and tEXt before the data, tEXt after it
};

Bytes gray_png_file(const GrayPng& choice, int width, int height, std::uint64_t seed) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  Bytes out;
  const std::size_t row_bytes = static_cast<std::size_t>(width) * choice.bit_depth / 8;
  // Smooth ramps with noise, so that every filter type wins on some row.
  Bytes pixels = random_bytes(row_bytes * height, seed);
  for (int y = 0; y < height; ++y)
    for (std::size_t x = 0; x < row_bytes; ++x)
      if ((x + y) % 3 != 0) pixels[y * row_bytes + x] = static_cast<unsigned char>(5 * x + 3 * y);
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = pixels.data() + y * row_bytes;
  png_set_write_fn(png, &out, append, nullptr);
  png_set_compression_buffer_size(png, choice.idat_bytes);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, choice.filters);
  png_set_IHDR(png, info, width, height, choice.bit_depth, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_text before{}, after{};
  char key[] = "Comment", first[] = "before the data", last[] = "after the data";
  before.compression = after.compression = PNG_TEXT_COMPRESSION_NONE;
  before.key = after.key = key;
  before.text = first, after.text = last;
  if (choice.ancillary) {
    png_set_gAMA(png, info, 0.5);
    png_color_8 bits{};
    bits.gray = static_cast<png_byte>(choice.bit_depth - 1);
    png_set_sBIT(png, info, &bits);
    png_set_text(png, info, &before, 1);
  }
  png_write_info(png, info);
  png_write_image(png, rows.data());
  if (choice.ancillary) png_set_text(png, info, &after, 1);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

TEST_CASE("grey PNGs go by libdeflate and read as libpng reads them, whatever their filters, chunks or damage",
          "[codecs][png]") {
  using curvesmooth::cli::decode_gray_png;
  std::vector<GrayPng> choices;
  for (const int depth : {8, 16})
    for (const int filters : {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG, PNG_FILTER_PAETH,
                              PNG_ALL_FILTERS})
      for (const bool ancillary : {false, true}) choices.push_back(GrayPng{depth, filters, 8192, ancillary});
  choices.push_back(GrayPng{8, PNG_ALL_FILTERS, 64, true});  // many IDAT chunks
  choices.push_back(GrayPng{16, PNG_ALL_FILTERS, 1, false});  // IDAT chunks of a byte each
  for (const GrayPng& choice : choices) {
    const Bytes bytes = gray_png_file(choice, 37, 23, static_cast<std::uint64_t>(choice.filters + choice.bit_depth));
    INFO("depth " << choice.bit_depth << ", filters " << choice.filters << ", IDAT " << choice.idat_bytes
                  << " bytes, ancillary " << choice.ancillary);
    const std::optional<cv::Mat> fast = decode_gray_png(bytes);
    REQUIRE(fast.has_value());  // the fast path takes it
    CHECK(same_image(*fast, opencv_decode(bytes)));
    check_decodes_as_opencv("grey PNG", bytes);
  }
  // Every byte of a small file changed in four ways, and every prefix: the fast path reads or declines, and the
  // decoder as a whole gives what OpenCV gives (an image, the same one, or none).
  const Bytes small = gray_png_file(GrayPng{8, PNG_ALL_FILTERS, 16, true}, 9, 7, 3);
  for (std::size_t at = 0; at < small.size(); ++at)
    for (const unsigned char flip : {0x01, 0x20, 0x80, 0xff}) {
      Bytes changed = small;
      changed[at] = static_cast<unsigned char>(changed[at] ^ flip);
      INFO("byte " << at << " ^ " << int(flip));
      const std::optional<cv::Mat> fast = decode_gray_png(changed);
      const cv::Mat expected = opencv_decode(changed);
      if (fast) CHECK(same_image(*fast, expected));
      CHECK(same_image(quiet_decode(changed), expected));
    }
  for (std::size_t length = 0; length < small.size(); ++length) {
    const Bytes prefix(small.begin(), small.begin() + static_cast<long>(length));
    INFO("prefix of " << length << " bytes");
    CHECK_FALSE(decode_gray_png(prefix).has_value());
    CHECK(same_image(quiet_decode(prefix), opencv_decode(prefix)));
  }
  // An ancillary chunk between two IDAT chunks breaks the image data's run: left to libpng.
  {
    const Bytes split = gray_png_file(GrayPng{8, PNG_ALL_FILTERS, 64, false}, 37, 23, 11);
    const auto length_at = [&](std::size_t at) {
      return (std::size_t{split[at]} << 24) | (std::size_t{split[at + 1]} << 16) | (std::size_t{split[at + 2]} << 8) |
             split[at + 3];
    };
    std::size_t at = 8, second_idat = 0;
    for (int idats = 0; at + 8 <= split.size(); at += 12 + length_at(at))
      if (std::memcmp(&split[at + 4], "IDAT", 4) == 0 && ++idats == 2) {
        second_idat = at;
        break;
      }
    REQUIRE(second_idat > 0);
    Bytes text = {0, 0, 0, 1, 't', 'E', 'X', 't', 'x'};
    const unsigned long crc = crc32(crc32(0, nullptr, 0), text.data() + 4, 5);
    for (const int shift : {24, 16, 8, 0}) text.push_back(static_cast<unsigned char>(crc >> shift));
    Bytes interrupted(split.begin(), split.begin() + static_cast<long>(second_idat));
    interrupted.insert(interrupted.end(), text.begin(), text.end());
    interrupted.insert(interrupted.end(), split.begin() + static_cast<long>(second_idat), split.end());
    CHECK_FALSE(decode_gray_png(interrupted).has_value());
    CHECK(same_image(quiet_decode(interrupted), opencv_decode(interrupted)));
  }
  // The fuzz target's seeds (tests/fuzz/corpus/png), among them what a review found the fast path read where libpng
  // refuses: a side over libpng's million pixels and a zlib window of 512 bytes that a match reaches past.
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CURVESMOOTH_PNG_SEEDS_DIR)) {
    const Bytes bytes = read_file(entry.path());
    const std::string name = entry.path().filename().string();
    INFO(name);
    const cv::Mat expected = opencv_decode(bytes);
    CHECK(same_image(quiet_decode(bytes), expected));
    if (name == "gray8_width_1000001.png" || name == "gray8_window_512.png") {
      CHECK(expected.empty());
      CHECK_FALSE(decode_gray_png(bytes).has_value());
    }
    ++seeds;
  }
  CHECK(seeds >= 9);
  // What it leaves to libpng.
  for (const PngVariant& other : {PngVariant{"gray 16-bit interlaced", 16, PNG_COLOR_TYPE_GRAY, false, true},
                                  PngVariant{"gray 4-bit", 4, PNG_COLOR_TYPE_GRAY},
                                  PngVariant{"palette 8-bit", 8, PNG_COLOR_TYPE_PALETTE},
                                  PngVariant{"RGB 8-bit", 8, PNG_COLOR_TYPE_RGB},
                                  PngVariant{"gray and alpha 8-bit", 8, PNG_COLOR_TYPE_GRAY_ALPHA}}) {
    INFO(other.name);
    CHECK_FALSE(decode_gray_png(png_file(other, 37, 23)).has_value());
  }
}

TEST_CASE("decode_image reads every TIFF variant as cv::imdecode does", "[codecs][tiff]") {
  std::vector<TiffVariant> variants;
  for (const int compression : {COMPRESSION_NONE, COMPRESSION_LZW, COMPRESSION_ADOBE_DEFLATE})
    for (const bool tiled : {false, true})
      for (const int samples : {1, 3, 4}) {
        const std::string how = std::string(tiled ? " tiled" : " striped") + " compression " + std::to_string(compression);
        variants.push_back({"8-bit uint x" + std::to_string(samples) + how, 8, samples, SAMPLEFORMAT_UINT, compression, tiled});
        variants.push_back({"16-bit uint x" + std::to_string(samples) + how, 16, samples, SAMPLEFORMAT_UINT, compression, tiled});
        variants.push_back({"16-bit int x" + std::to_string(samples) + how, 16, samples, SAMPLEFORMAT_INT, compression, tiled});
        variants.push_back({"32-bit int x" + std::to_string(samples) + how, 32, samples, SAMPLEFORMAT_INT, compression, tiled});
        variants.push_back({"32-bit float x" + std::to_string(samples) + how, 32, samples, SAMPLEFORMAT_IEEEFP, compression, tiled});
      }
  variants.push_back({"8-bit int gray", 8, 1, SAMPLEFORMAT_INT});
  variants.push_back({"64-bit float gray", 64, 1, SAMPLEFORMAT_IEEEFP});
  variants.push_back({"8-bit gray two pages", 8, 1, SAMPLEFORMAT_UINT, COMPRESSION_LZW, false, 2});
  variants.push_back({"16-bit RGB two pages", 16, 3, SAMPLEFORMAT_UINT, COMPRESSION_NONE, true, 2});
  variants.push_back({"8-bit gray and alpha", 8, 2, SAMPLEFORMAT_UINT, COMPRESSION_NONE, false, 1, PHOTOMETRIC_MINISBLACK});
  variants.push_back({"8-bit white is zero", 8, 1, SAMPLEFORMAT_UINT, COMPRESSION_NONE, false, 1, PHOTOMETRIC_MINISWHITE});
  variants.push_back({"8-bit palette", 8, 1, SAMPLEFORMAT_UINT, COMPRESSION_LZW, false, 1, PHOTOMETRIC_PALETTE});
  variants.push_back({"1-bit bilevel", 1, 1, SAMPLEFORMAT_UINT, COMPRESSION_NONE});
  for (const int orientation : {ORIENTATION_TOPRIGHT, ORIENTATION_BOTRIGHT, ORIENTATION_BOTLEFT, ORIENTATION_LEFTTOP,
                                ORIENTATION_RIGHTTOP, ORIENTATION_RIGHTBOT, ORIENTATION_LEFTBOT}) {
    const std::string turned = " orientation " + std::to_string(orientation);
    variants.push_back({"8-bit RGB" + turned, 8, 3, SAMPLEFORMAT_UINT, COMPRESSION_NONE, false, 1, -1, orientation});
    variants.push_back({"8-bit gray tiled" + turned, 8, 1, SAMPLEFORMAT_UINT, COMPRESSION_NONE, true, 1, -1, orientation});
    variants.push_back({"16-bit gray" + turned, 16, 1, SAMPLEFORMAT_UINT, COMPRESSION_NONE, false, 1, -1, orientation});
    variants.push_back({"32-bit float RGBA" + turned, 32, 4, SAMPLEFORMAT_IEEEFP, COMPRESSION_NONE, false, 1, -1, orientation});
  }
  for (const TiffVariant& variant : variants) {
    const Bytes bytes = tiff_file(variant, 37, 23);
    if (opencv_decode(bytes).empty()) {  // a variant OpenCV refuses (32-bit integer RGB): so must we
      INFO("TIFF " << variant.name);
      CHECK(quiet_decode(bytes).empty());
      continue;
    }
    check_decodes_as_opencv("TIFF " + variant.name, bytes);
  }
}

TEST_CASE("decode_image reads gray colour and progressive JPEGs as cv::imdecode does", "[codecs][jpeg]") {
  // Smooth content, so that a prefix holds whole rows of blocks and a cut never falls before the first.
  cv::Mat colour(256, 96, CV_8UC3);
  for (int y = 0; y < colour.rows; ++y)
    for (int x = 0; x < colour.cols; ++x) colour.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 2, y, (x * y) % 256);
  colour += random_image(256, 96, CV_8UC3, 3) / 16;
  cv::Mat gray;
  cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
  for (const bool progressive : {false, true})
    for (const cv::Mat& image : {gray, colour}) {
      Bytes bytes;
      cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_PROGRESSIVE, progressive ? 1 : 0});
      check_decodes_as_opencv(std::string("JPEG ") + (image.channels() == 1 ? "gray" : "colour") +
                                  (progressive ? " progressive" : ""),
                              bytes);
    }
  // An EXIF orientation of 6 (turn 90 degrees), which IMREAD_UNCHANGED ignores: APP1 right after SOI.
  Bytes bytes;
  cv::imencode(".jpg", colour, bytes);
  const Bytes app1 = {0xFF, 0xE1, 0, 34, 'E', 'x', 'i', 'f', 0, 0, 'I', 'I', 42, 0, 8, 0, 0, 0, 1, 0,
                      0x12, 0x01, 3, 0, 1, 0, 0, 0, 6, 0, 0, 0, 0, 0, 0, 0};
  bytes.insert(bytes.begin() + 2, app1.begin(), app1.end());
  CHECK(decode_image(bytes).size() == colour.size());
  check_decodes_as_opencv("JPEG with EXIF orientation 6", bytes);
}

TEST_CASE("BMP and PGM go through the plugin and read as cv::imdecode does", "[codecs][plugin]") {
  for (const char* extension : {".bmp", ".pgm"}) {
    Bytes bytes;
    REQUIRE(cv::imencode(extension, random_image(23, 37, extension == std::string(".bmp") ? CV_8UC3 : CV_8UC1, 9), bytes));
    check_decodes_as_opencv(extension, bytes, /*native=*/false);
  }
  CHECK(decode_image(Bytes{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'}).empty());
}

TEST_CASE("encode_image writes the bytes cv::imencode writes and lossless ones read back unchanged", "[codecs][encode]") {
  struct Case {
    const char* extension;
    int type;
  };
  std::vector<Case> cases;
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) cases.push_back({".png", type});
  for (const int depth : {CV_8U, CV_8S, CV_16U, CV_16S, CV_32S, CV_32F, CV_64F})
    for (const int channels : {1, 3, 4}) cases.push_back({".tif", CV_MAKETYPE(depth, channels)});
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC3}) cases.push_back({".jpg", type});
  cases.push_back({".tiff", CV_8UC1});
  cases.push_back({".bmp", CV_8UC3});
  cases.push_back({".pgm", CV_8UC1});
  for (const Case& c : cases) {
    INFO(c.extension << " type " << c.type);
    const cv::Mat image = random_image(67, 45, c.type, static_cast<std::uint64_t>(c.type));
    Bytes ours, theirs;
    bool encoded = false;
    try {
      encoded = cv::imencode(c.extension, image, theirs);
    } catch (const cv::Exception&) {
      encoded = false;  // OpenCV's TIFF writer cannot swap channels of 8S and 16S images
    }
    CHECK(encode_image(c.extension, image, ours) == encoded);
    if (!encoded) continue;
    CHECK(ours == theirs);
    const bool lossy = c.type == CV_32FC3 || c.extension == std::string(".jpg");  // CV_32FC3 TIFF is SGILOG
    if (!lossy) CHECK(same_image(opencv_decode(ours), image));
    CHECK(same_image(decode_image(ours), opencv_decode(ours)));
  }
  // Depths PNG lacks are converted to 8 bits first, as imencode does.
  Bytes ours, theirs;
  const cv::Mat labels = random_image(10, 10, CV_32SC1, 1);
  REQUIRE(encode_image(".png", labels, ours));
  REQUIRE(cv::imencode(".png", labels, theirs));
  CHECK(ours == theirs);
}

TEST_CASE("have_image_writer answers as cv::haveImageWriter", "[codecs][encode]") {
  for (const char* name : {"a.png", "a.PNG", "b/c.tif", "c.tiff", "d.jpg", "d.jpeg", "d.jpe", "e.bmp", "f.pgm",
                           "g.webp", "h.exr", "i.xyz", "noextension", "dir.d/file", "a.png~", "x.jp2"}) {
    INFO(name);
    CHECK(have_image_writer(name) == cv::haveImageWriter(name));
  }
}

TEST_CASE("without the plugin the CLI reads PNG and names the plugin in one error line for BMP", "[codecs][plugin][cli]") {
  // A copy of the CLI in a folder of its own, where neither the build tree's nor the installed plugin is.
  namespace fs = std::filesystem;
  const fs::path folder = scratch("no_plugin");
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::copy_file(CURVESMOOTH_CLI, folder / "curvesmooth");
  cv::Mat mask(40, 40, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {20, 20}, 12, 255, -1);
  REQUIRE(cv::imwrite((folder / "in.png").string(), mask));
  REQUIRE(cv::imwrite((folder / "in.bmp").string(), mask));
  const auto run = [&](const std::string& arguments) {
    const std::string command = "cd '" + folder.string() + "' && env -u CURVESMOOTH_CODECS_PLUGIN ./curvesmooth " +
                                arguments + " -q 2> err.txt";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run("in.png -o out.png") == 0);
  CHECK(cv::imread((folder / "out.png").string(), cv::IMREAD_UNCHANGED).size() == mask.size());
  CHECK(run("in.bmp -o out2.png") == 3);  // as for an input that is not an image
  const Bytes err = read_file(folder / "err.txt");
  const std::string text(err.begin(), err.end());
  INFO(text);
  CHECK(text.rfind("curvesmooth: error: in.bmp: format BMP needs libcurvesmooth_opencv_codecs.so: ", 0) == 0);
  CHECK(std::count(text.begin(), text.end(), '\n') == 1);
  CHECK(run("in.png -o out.bmp") == 3);  // a writer only the plugin has
  fs::remove_all(folder);
}
