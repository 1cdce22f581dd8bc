#include <curvesmooth/errors.hpp>
#include <curvesmooth/threshold.hpp>

#include "format_number.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace curvesmooth {

namespace {

bool is_constant(const cv::Mat& channel) {
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(channel, &lo, &hi);
  return lo == hi;
}

// The single channel that carries the shape, as CV_32F (exact for 8- and 16-bit integers).
cv::Mat intensity_of(const cv::Mat& image) {
  cv::Mat single;
  const int channels = image.channels();
  if (channels == 1) {
    single = image;
  } else {
    std::vector<cv::Mat> planes;
    cv::split(image, planes);
    const bool has_alpha = channels == 2 || channels == 4;
    if (has_alpha && !is_constant(planes.back())) {
      single = planes.back();
    } else if (channels == 2) {
      single = planes[0];
    } else {
      cv::Mat colour;
      if (channels == 4) {
        cv::merge(std::vector<cv::Mat>(planes.begin(), planes.begin() + 3), colour);
      } else {
        colour = image;
      }
      // cvtColor takes 8U, 16U and 32F only.
      if (colour.depth() != CV_8U && colour.depth() != CV_16U && colour.depth() != CV_32F)
        colour.convertTo(colour, CV_32F);
      cv::cvtColor(colour, single, cv::COLOR_BGR2GRAY);
    }
  }
  cv::Mat value;
  single.convertTo(value, CV_32F);
  return value;
}

// 255 where the intensity is finite (NaN and +-inf come from float TIFFs and EXRs).
cv::Mat finite_mask(const cv::Mat& value) {
  cv::Mat finite(value.size(), CV_8UC1);
  for (int r = 0; r < value.rows; ++r) {
    const float* row = value.ptr<float>(r);
    unsigned char* out = finite.ptr<unsigned char>(r);
    for (int c = 0; c < value.cols; ++c) out[c] = std::isfinite(row[c]) ? 255 : 0;
  }
  return finite;
}

// Otsu's threshold: the T that maximizes the between-class variance of {v <= T} and {v > T}.
// Integer images use one bin per intensity (as cv::threshold does for 8 bit); others 1024 bins.
double otsu_threshold(const cv::Mat& value, const cv::Mat& finite, double lo, double hi, bool integer_bins) {
  const int bins = integer_bins ? static_cast<int>(std::min(hi - lo + 1.0, 65536.0)) : 1024;
  const double scale = (bins - 1) / (hi - lo);
  std::vector<double> histogram(bins, 0.0);
  double total = 0.0;
  for (int r = 0; r < value.rows; ++r) {
    const float* row = value.ptr<float>(r);
    const unsigned char* use = finite.ptr<unsigned char>(r);
    for (int c = 0; c < value.cols; ++c) {
      if (!use[c]) continue;  // non-finite pixels do not vote
      total += 1.0;
      const int k = static_cast<int>(std::lround((row[c] - lo) * scale));
      histogram[std::clamp(k, 0, bins - 1)] += 1.0;
    }
  }
  double sum_all = 0.0;
  for (int k = 0; k < bins; ++k) sum_all += k * histogram[k];
  double weight_low = 0.0, sum_low = 0.0, best_sigma = -1.0;
  int best = 0;
  for (int k = 0; k < bins - 1; ++k) {
    weight_low += histogram[k];
    sum_low += k * histogram[k];
    const double weight_high = total - weight_low;
    if (weight_low == 0.0 || weight_high == 0.0) continue;
    const double mean_low = sum_low / weight_low, mean_high = (sum_all - sum_low) / weight_high;
    const double sigma = weight_low * weight_high * (mean_low - mean_high) * (mean_low - mean_high);
    if (sigma > best_sigma) best_sigma = sigma, best = k;
  }
  return lo + (best + 0.5) / scale;  // halfway between bin `best` and the next one
}

}  // namespace

void validate(const ThresholdOptions& options) {
  if (!std::isfinite(options.value)) throw InvalidInput("threshold value must be finite, got " + format_number(options.value));
  if (options.adaptive_block_px != 0 && (options.adaptive_block_px < 3 || options.adaptive_block_px % 2 == 0))
    throw InvalidInput("adaptive block size must be odd and >= 3 (or 0 = automatic), got " +
                       std::to_string(options.adaptive_block_px));
  if (!std::isfinite(options.adaptive_offset))
    throw InvalidInput("adaptive offset must be finite, got " + format_number(options.adaptive_offset));
  if (!std::isfinite(options.blur_sigma_px) || options.blur_sigma_px < 0.0)
    throw InvalidInput("blur sigma must be finite and >= 0, got " + format_number(options.blur_sigma_px));
}

cv::Mat threshold_image(const cv::Mat& image, const ThresholdOptions& options) {
  validate(options);
  if (image.empty()) throw InvalidInput("image is empty");
  if (image.dims != 2) throw InvalidInput("image must be 2-dimensional, got " + std::to_string(image.dims));
  if (image.channels() > 4)
    throw InvalidInput("image must have 1 to 4 channels, got " + std::to_string(image.channels()));

  // A single-channel 8- or 16-bit image of at most two values (a mask, the common input) answered on its own
  // integers, which float holds exactly: the general path's answer without its float copy of the image (16 MB at
  // 2048 px, 4 % of such a job).
  if (image.channels() == 1 && (image.depth() == CV_8U || image.depth() == CV_16U)) {
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(image, &lo, &hi);
    if (lo == hi || cv::countNonZero(image == lo) + cv::countNonZero(image == hi) == static_cast<int>(image.total())) {
      cv::Mat mask = lo == hi ? cv::Mat(image.size(), CV_8UC1, cv::Scalar(lo != 0.0 ? 255 : 0)) : cv::Mat(image == hi);
      if (options.invert) cv::bitwise_not(mask, mask);
      return mask;
    }
  }

  cv::Mat value = intensity_of(image);
  // Non-finite pixels take no part in the threshold and end as background: one +inf made Otsu's
  // range infinite and emptied the mask (issue 18). For the blur they take the lowest finite value.
  const cv::Mat finite = finite_mask(value);
  const bool all_finite = cv::countNonZero(finite) == static_cast<int>(value.total());
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(value, &lo, &hi, nullptr, nullptr, all_finite ? cv::noArray() : cv::InputArray(finite));
  if (!all_finite) value.setTo(lo, ~finite);
  cv::Mat mask;
  if (lo == hi) {
    mask = cv::Mat(value.size(), CV_8UC1, cv::Scalar(lo != 0.0 ? 255 : 0));
  } else if (cv::countNonZero(value == lo) + cv::countNonZero(value == hi) == static_cast<int>(value.total())) {
    mask = value == hi;  // two-valued: a mask already
  } else {
    if (options.blur_sigma_px > 0.0) {
      cv::GaussianBlur(value, value, cv::Size(0, 0), options.blur_sigma_px, options.blur_sigma_px,
                       cv::BORDER_REPLICATE);
      cv::minMaxLoc(value, &lo, &hi);
    }
    switch (options.method) {
      case ThresholdMethod::Fixed:
        mask = value > options.value;
        break;
      case ThresholdMethod::Otsu: {
        if (lo == hi) {
          mask = cv::Mat(value.size(), CV_8UC1, cv::Scalar(0));
          break;
        }
        const bool integer_bins = options.blur_sigma_px == 0.0 && image.depth() <= CV_32S;
        mask = value > otsu_threshold(value, finite, lo, hi, integer_bins);
        break;
      }
      case ThresholdMethod::Adaptive: {
        cv::Mat scaled;  // cv::adaptiveThreshold takes 8 bit only
        cv::normalize(value, scaled, 0, 255, cv::NORM_MINMAX, CV_8U);
        int block = options.adaptive_block_px;
        if (block == 0) block = std::max(3, (std::min(value.rows, value.cols) / 8) | 1);
        // OpenCV keeps src > mean - C, so C = -offset asks for src > mean + offset.
        cv::adaptiveThreshold(scaled, mask, 255, cv::ADAPTIVE_THRESH_GAUSSIAN_C, cv::THRESH_BINARY, block,
                              -options.adaptive_offset);
        break;
      }
    }
  }
  if (!all_finite) mask.setTo(0, ~finite);
  if (options.invert) cv::bitwise_not(mask, mask);
  return mask;
}

int count_non_finite(const cv::Mat& image) {
  if (image.empty() || (image.depth() != CV_32F && image.depth() != CV_64F && image.depth() != CV_16F)) return 0;
  const cv::Mat flat = image.isContinuous() ? image : image.clone();
  cv::Mat samples;
  flat.reshape(1, static_cast<int>(flat.total())).convertTo(samples, CV_32F);  // one row per pixel
  int count = 0;
  for (int r = 0; r < samples.rows; ++r) {
    const float* row = samples.ptr<float>(r);
    count += std::any_of(row, row + samples.cols, [](float v) { return !std::isfinite(v); });
  }
  return count;
}

}  // namespace curvesmooth
