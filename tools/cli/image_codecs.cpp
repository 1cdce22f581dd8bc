#include "image_codecs.hpp"

#include "codec_plugin.hpp"
#include "native_codecs.hpp"

#include <cctype>
#include <cstdlib>
#include <cstring>

namespace curvesmooth::cli {

namespace {

bool starts_with(const std::vector<unsigned char>& bytes, const char* signature, std::size_t length) {
  return bytes.size() >= length && std::memcmp(bytes.data(), signature, length) == 0;
}

// The format named in the plugin's error message (the decoding itself is OpenCV's choice).
std::string format_name(const std::vector<unsigned char>& bytes) {
  if (starts_with(bytes, "BM", 2)) return "BMP";
  if (bytes.size() >= 2 && bytes[0] == 'P' && std::isdigit(bytes[1])) return "PNM";
  if (starts_with(bytes, "RIFF", 4)) return "WebP";
  return "other than PNG, TIFF and JPEG";
}

// The extension as OpenCV's findEncoder reads it: the letters and digits after the last '.', lower case.
std::string encoder_extension(const std::string& name) {
  if (name.size() <= 1) return "";
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos) return "";
  std::string extension;
  for (std::size_t k = dot + 1; k < name.size() && extension.size() < 128 && std::isalnum(static_cast<unsigned char>(name[k])); ++k)
    extension += static_cast<char>(std::tolower(static_cast<unsigned char>(name[k])));
  return extension;
}

// OpenCV's configuration parameter (core's parseOption for size_t): digits, then nothing, KB or MB (also Kb, kb,
// Mb, mb). OpenCV stops at start on anything else; we keep the default then.
unsigned long long limit(const char* name, unsigned long long fallback) {
  const char* text = std::getenv(name);
  if (!text || !std::isdigit(static_cast<unsigned char>(*text))) return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  const std::string suffix = end;
  if (suffix.empty()) return value;
  if (suffix == "KB" || suffix == "Kb" || suffix == "kb") return value << 10;
  if (suffix == "MB" || suffix == "Mb" || suffix == "mb") return value << 20;
  return fallback;
}

}  // namespace

bool size_allowed(long long width, long long height) {
  static const unsigned long long max_width = limit("OPENCV_IO_MAX_IMAGE_WIDTH", 1ull << 20);
  static const unsigned long long max_height = limit("OPENCV_IO_MAX_IMAGE_HEIGHT", 1ull << 20);
  static const unsigned long long max_pixels = limit("OPENCV_IO_MAX_IMAGE_PIXELS", 1ull << 30);
  return width > 0 && height > 0 && static_cast<unsigned long long>(width) <= max_width &&
         static_cast<unsigned long long>(height) <= max_height &&
         static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height) <= max_pixels;
}

cv::Mat decode_image(const std::vector<unsigned char>& bytes) {
  // OpenCV picks the decoder by these signatures (imgcodecs' findDecoder); no other decoder claims them.
  std::optional<cv::Mat> image;
  std::string format;
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n", 8))
    image = decode_png(bytes), format = "PNG";
  else if (starts_with(bytes, "II\x2a\x00", 4) || starts_with(bytes, "MM\x00\x2a", 4) ||
           starts_with(bytes, "II\x2b\x00", 4) || starts_with(bytes, "MM\x00\x2b", 4))
    image = decode_tiff(bytes), format = "TIFF";
  else if (starts_with(bytes, "\xFF\xD8\xFF", 3))
    image = decode_jpeg(bytes), format = "JPEG";
  else
    return plugin_decode(bytes, format_name(bytes));
  if (image) return *image;
  return plugin_decode(bytes, format + " (this variant)");  // left to OpenCV: see native_codecs.hpp
}

namespace {

// PNG, TIFF and JPEG here; nullopt for the plugin. cv::Exception (a cvtColor OpenCV's encoder also fails on)
// is a failure, as imencode's exception was.
std::optional<bool> encode_natively(const std::string& format, const cv::Mat& image, std::vector<unsigned char>& bytes) {
  try {
    if (format == "png") {
      // imencode converts depths the encoder lacks to 8 bits (saturating, rounding).
      if (image.depth() == CV_8U || image.depth() == CV_16U) return encode_png(image, bytes);
      cv::Mat eight_bit;
      image.convertTo(eight_bit, CV_8U);
      return encode_png(eight_bit, bytes);
    }
    if (format == "tif" || format == "tiff") {
      if (image.depth() != CV_16F) return encode_tiff(image, bytes);
      cv::Mat eight_bit;
      image.convertTo(eight_bit, CV_8U);
      return encode_tiff(eight_bit, bytes);
    }
    if (format == "jpg" || format == "jpeg" || format == "jpe") {
      if (image.depth() == CV_8U) return encode_jpeg(image, bytes);
      cv::Mat eight_bit;
      image.convertTo(eight_bit, CV_8U);
      return encode_jpeg(eight_bit, bytes);
    }
  } catch (const cv::Exception&) {
    bytes.clear();
    return false;
  }
  return std::nullopt;
}

}  // namespace

bool encode_image(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& bytes) {
  const std::string format = encoder_extension(extension);
  if (image.empty() || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) return false;
  if (const std::optional<bool> done = encode_natively(format, image, bytes)) return *done;
  bytes.clear();
  return plugin_encode(extension, image, bytes);
}

bool have_image_writer(const std::string& extension_or_path) {
  const std::string format = encoder_extension(extension_or_path);
  for (const char* native : {"png", "tif", "tiff", "jpeg", "jpg", "jpe"})
    if (format == native) return true;
  return plugin_have_image_writer(extension_or_path, "." + format);
}

}  // namespace curvesmooth::cli
