// The library in ten lines: read an image, make it a mask, smooth it, write the result.
// Built against the installed package by the test `package_example_builds`.
#include <curvesmooth/curvesmooth.hpp>

#include <opencv2/imgcodecs.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: example_smooth INPUT.png OUTPUT.png\n";
    return 2;
  }
  try {
    const cv::Mat mask = curvesmooth::threshold_image(cv::imread(argv[1], cv::IMREAD_UNCHANGED));
    curvesmooth::Options options;
    options.radius_px = 6.0;  // blobs thinner than about 6 px vanish
    const curvesmooth::Result result = curvesmooth::smooth(mask, options);
    cv::imwrite(argv[2], result.mask);
    std::cout << result.contours.size() << " contours, energy " << result.report.energy << "\n";
  } catch (const curvesmooth::Error& e) {
    std::cerr << "example_smooth: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
