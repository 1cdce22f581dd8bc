#pragma once
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace curvesmooth::cli {

/// A non-interlaced 8- or 16-bit grey PNG decoded as decode_png decodes it (the same pixels: 16-bit samples in the
/// machine's order, ancillary chunks ignored), with libdeflate; std::nullopt for any other PNG, and for any
/// irregularity (a bad critical CRC, a broken stream, an unknown critical chunk, a side over libpng's million, a
/// zlib window smaller than the image), which decode_png's libpng reads or refuses as it did. A crafted stream
/// that uses deflate's reserved codes with a matching checksum is read where libpng refuses it (gray_png.cpp).
std::optional<cv::Mat> decode_gray_png(const std::vector<unsigned char>& bytes);

}  // namespace curvesmooth::cli
