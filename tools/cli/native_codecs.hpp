#pragma once
// The PNG, TIFF and JPEG codecs of image_codecs.cpp, each mirroring what OpenCV 4.6's codec does with the
// same library. A decoder returns std::nullopt for a variant it leaves to OpenCV (the plugin), an empty Mat
// for bytes OpenCV would not decode, else the image.
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace curvesmooth::cli {

/// Whether OpenCV accepts an image of this size (imgcodecs' validateInputImageSize: at most 2^20 per side
/// and 2^30 pixels unless OPENCV_IO_MAX_IMAGE_WIDTH / _HEIGHT / _PIXELS say otherwise).
bool size_allowed(long long width, long long height);

std::optional<cv::Mat> decode_png(const std::vector<unsigned char>& bytes);
/// decode_png without its grey fast path (gray_png.hpp): libpng for every variant (the fuzz target's reference).
cv::Mat decode_png_by_libpng(const std::vector<unsigned char>& bytes);
std::optional<cv::Mat> decode_tiff(const std::vector<unsigned char>& bytes);
std::optional<cv::Mat> decode_jpeg(const std::vector<unsigned char>& bytes);

/// 8/16-bit 1, 3 or 4 channels, as PngEncoder with default parameters; false for other types.
bool encode_png(const cv::Mat& image, std::vector<unsigned char>& bytes);
/// 8-bit 1, 3 or 4 channels (alpha dropped), as JpegEncoder with default parameters (quality 95).
bool encode_jpeg(const cv::Mat& image, std::vector<unsigned char>& bytes);
/// 1, 3 or 4 channels of 8/16/32-bit integers, 32-bit float but 3 channels, 64-bit float, as TiffEncoder
/// (LZW with the horizontal predictor for 8 and 16 bits, 32 and 64 bits uncompressed);
/// std::nullopt for what is left to OpenCV (CV_32FC3, written as SGILOG).
std::optional<bool> encode_tiff(const cv::Mat& image, std::vector<unsigned char>& bytes);

}  // namespace curvesmooth::cli
