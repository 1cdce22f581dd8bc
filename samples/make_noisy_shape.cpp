// Makes samples/noisy_shape.png, the synthetic sample: a five-pointed blob whose boundary was
// moved radially by uniform noise (as the paper made its noisy inputs), plus segmentation-like
// debris: speckles outside, pinholes inside, one thin spur. Deterministic (fixed seed).
// Build and run from the repository root:
//   g++ -std=c++17 samples/make_noisy_shape.cpp $(pkg-config --cflags --libs opencv4) -o /tmp/make_noisy_shape
//   /tmp/make_noisy_shape samples/noisy_shape.png
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const int width = 160, height = 120;
  std::mt19937 random(2009);
  std::uniform_real_distribution<double> noise(-3.0, 3.0);
  std::vector<cv::Point> boundary;
  for (int k = 0; k < 240; ++k) {
    const double t = 2.0 * M_PI * k / 240;
    const double r = 38.0 + 9.0 * std::cos(5.0 * t) + noise(random);
    boundary.emplace_back(static_cast<int>(std::lround(80 + r * std::cos(t))),
                          static_cast<int>(std::lround(60 + r * std::sin(t))));
  }
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{boundary}, cv::Scalar(255));
  cv::line(mask, {118, 60}, {150, 52}, cv::Scalar(255), 1);  // a one-pixel spur
  std::uniform_int_distribution<int> x(0, width - 1), y(0, height - 1), size(1, 3);
  for (int k = 0; k < 60; ++k) {  // speckles outside and pinholes inside
    const cv::Point p(x(random), y(random));
    const int s = size(random);
    const bool inside = mask.at<unsigned char>(p) != 0;
    cv::rectangle(mask, cv::Rect(p.x, p.y, s, s), cv::Scalar(inside ? 0 : 255), cv::FILLED);
  }
  return cv::imwrite(argv[1], mask) ? 0 : 1;
}
