#pragma once
#include <opencv2/core.hpp>

#include <string>

namespace curvesmooth::cli {

/// Refuses an image over the pixel budget, naming its size and the flag.
/// \throw Failure{kBadInput} when width * height > max_pixels.
void check_pixel_budget(const std::string& name, long long width, long long height, long long max_pixels);

/// The image in `name` as OpenCV decodes it (IMREAD_UNCHANGED; image_codecs.hpp). The size is checked against
/// the budget from the header before decoding where the format allows it, else after.
/// \throw Failure{kBadInput} with one line naming the file: missing, a folder, unreadable, not an image, or a
/// format that needs the codec plugin when it cannot be loaded.
cv::Mat read_image(const std::string& name, long long max_pixels);

}  // namespace curvesmooth::cli
