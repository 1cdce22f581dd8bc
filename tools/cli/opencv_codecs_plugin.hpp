#pragma once
// The C ABI of libcurvesmooth_opencv_codecs.so, the plugin that wraps OpenCV's codecs (opencv_codecs_plugin.cpp)
// and that codec_plugin.cpp loads with dlopen. Both sides use the same libopencv_core, so a cv::Mat and a
// std::vector cross as opaque pointers; no exception crosses.
#include <cstddef>

extern "C" {
/// cv::imdecode(bytes, IMREAD_UNCHANGED) into *(cv::Mat*)image; 1 when an image came out, else 0.
int curvesmooth_imdecode(const unsigned char* bytes, std::size_t size, void* image);
/// cv::imencode(extension, *(const cv::Mat*)image, *(std::vector<unsigned char>*)bytes); 1 on success, else 0.
int curvesmooth_imencode(const char* extension, const void* image, void* bytes);
/// cv::haveImageWriter(path): 1 or 0.
int curvesmooth_have_image_writer(const char* path);
}
