#pragma once
// The CLI's image reading and writing, with cv::imdecode / cv::imencode / cv::haveImageWriter's semantics
// (OpenCV 4.6, IMREAD_UNCHANGED). PNG, TIFF and JPEG are decoded here with libpng, libtiff and libjpeg, as
// OpenCV's own codecs do it; every other format goes to OpenCV's codecs in a plugin loaded only then
// (issue 15: libopencv_imgcodecs pulls in GDAL, 141 libraries and 0.15 s at every process start).
#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace curvesmooth::cli {

/// The plugin that holds OpenCV's codecs could not be loaded; what() names the format, the file and why.
struct CodecPluginMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The image in `bytes` as cv::imdecode(bytes, cv::IMREAD_UNCHANGED) returns it (BGR / BGRA channel order,
/// depth kept, no EXIF rotation); an empty Mat when the bytes are not an image OpenCV reads.
/// Never prints: codec errors and warnings become an empty result.
/// \throw CodecPluginMissing when the bytes need OpenCV's codecs and the plugin cannot be loaded.
cv::Mat decode_image(const std::vector<unsigned char>& bytes);

/// `image` encoded as cv::imencode(extension, image, bytes) does, with default parameters.
/// \return false when the format cannot encode the image (cv::imencode would throw or return false).
/// \throw CodecPluginMissing as decode_image.
bool encode_image(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& bytes);

/// Whether OpenCV has a writer for the extension (".png") or the path's extension, as cv::haveImageWriter.
/// \throw CodecPluginMissing as decode_image, for an extension not handled here.
bool have_image_writer(const std::string& extension_or_path);

}  // namespace curvesmooth::cli
