// libFuzzer target: smooth() and smooth_labels() on small masks, bits or grey levels, with the options
// drawn from the input too. curvesmooth::Error is an answer; any other exception, a crash or a
// sanitizer report is a finding (issue 18).
#include <curvesmooth/curvesmooth.hpp>

#include "fuzz_input.hpp"

#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const int width = in.in(1, 32), height = in.in(1, 32);
  const int kind = in.in(0, 2);  // 0: one bit a pixel, 1: grey through threshold_image, 2: a label image
  curvesmooth::Options options;
  options.radius_px = 0.5 + in.byte() / 16.0;  // 0.5 to 16.4 px
  options.model = in.byte() % 2 ? curvesmooth::Model::Paper : curvesmooth::Model::Polished;
  options.corners = in.byte() % 4 == 0;
  options.mesh = in.byte() % 3 == 0 ? curvesmooth::MeshMode::Uniform : curvesmooth::MeshMode::Adaptive;
  // From the default, 0.5 px, up: finer meshes are the solver's own cost, which sanitizers slow tenfold.
  options.min_size_px = 0.5 + in.byte() / 64.0;
  if (options.model == curvesmooth::Model::Polished) {
    options.polish_px = in.byte() / 32.0;
    if (!options.corners) options.data_sigma_px = in.byte() / 64.0;
  }
  options.max_pixels = 32 * 32;

  cv::Mat image(height, width, kind == 2 ? CV_16UC1 : CV_8UC1, cv::Scalar(0));
  std::uint8_t bits = 0;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      if (kind == 0) {
        const int bit = r * width + c;
        if (bit % 8 == 0) bits = in.byte();
        image.at<std::uint8_t>(r, c) = (bits >> (bit % 8)) & 1 ? 255 : 0;
      } else if (kind == 1) {
        image.at<std::uint8_t>(r, c) = in.byte();
      } else {
        image.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(in.byte() % 5);  // 4 labels and 0
      }
    }
  try {
    if (kind == 2) {
      curvesmooth::LabelOptions label_options;
      label_options.smoothing = options;
      curvesmooth::smooth_labels(image, label_options);
    } else {
      cv::Mat mask = image;
      if (kind == 1) {
        curvesmooth::ThresholdOptions threshold;
        threshold.method = static_cast<curvesmooth::ThresholdMethod>(in.in(0, 2));
        threshold.value = in.byte();
        threshold.blur_sigma_px = in.byte() % 4 == 0 ? in.byte() / 32.0 : 0.0;
        threshold.invert = in.byte() % 2;
        mask = curvesmooth::threshold_image(image, threshold);
      }
      const curvesmooth::Result result = curvesmooth::smooth(mask, options);
      curvesmooth::contours_to_geojson(result.contours, 3);
    }
  } catch (const curvesmooth::Error&) {
  }
  return 0;
}
