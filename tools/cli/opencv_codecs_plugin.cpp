// libcurvesmooth_opencv_codecs.so: OpenCV's codecs behind a C ABI, for the formats the CLI does not decode
// itself (BMP, PNM, WebP, JPEG 2000, EXR, ...). Only this library links libopencv_imgcodecs.
#include "opencv_codecs_plugin.hpp"

#include <opencv2/imgcodecs.hpp>

#include <vector>

extern "C" {

int curvesmooth_imdecode(const unsigned char* bytes, std::size_t size, void* image) {
  cv::Mat& out = *static_cast<cv::Mat*>(image);
  try {
    const cv::Mat buffer(1, static_cast<int>(size), CV_8UC1, const_cast<unsigned char*>(bytes));
    out = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (...) {
    out.release();
  }
  return out.empty() ? 0 : 1;
}

int curvesmooth_imencode(const char* extension, const void* image, void* bytes) {
  try {
    return cv::imencode(extension, *static_cast<const cv::Mat*>(image),
                        *static_cast<std::vector<unsigned char>*>(bytes)) ? 1 : 0;
  } catch (...) {
    return 0;
  }
}

int curvesmooth_have_image_writer(const char* path) {
  try {
    return cv::haveImageWriter(path) ? 1 : 0;
  } catch (...) {
    return 0;
  }
}
}
