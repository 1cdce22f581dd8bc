#pragma once
// Loads libcurvesmooth_opencv_codecs.so (OpenCV's codecs) on first use, with dlopen.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace curvesmooth::cli {

/// The plugin's file name.
extern const char* const kCodecPluginName;

/// cv::imdecode(bytes, IMREAD_UNCHANGED) in the plugin. \throw CodecPluginMissing naming `format`.
cv::Mat plugin_decode(const std::vector<unsigned char>& bytes, const std::string& format);
/// cv::imencode in the plugin. \throw CodecPluginMissing.
bool plugin_encode(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& bytes);
/// cv::haveImageWriter in the plugin. \throw CodecPluginMissing.
bool plugin_have_image_writer(const std::string& path, const std::string& format);

}  // namespace curvesmooth::cli
