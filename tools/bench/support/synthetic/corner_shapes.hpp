#pragma once
#include <curvesmooth/geometry.hpp>
#include <curvesmooth/smooth.hpp>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace curvesmooth::synthetic {

/// Test shapes of corner keeping (issue 6) in pixel coordinates of a square image, with their clean
/// geometry so outputs can be measured against it. Noise as in the paper: the clean outline sampled
/// every 2 px, each sample moved radially from the shape's centre by uniform noise in [-amplitude, amplitude].
struct CornerShape {
  std::string name;
  std::vector<Point2> polygon;  // clean corners in order (empty for the circle)
  Point2 centre;                // circle centre, and the centre of the radial noise
  double radius = 0.0;          // circle radius (0 for polygons)
  cv::Mat mask;                 // CV_8UC1, 255 inside the noisy outline
};

CornerShape noisy_square(int size = 512, double amplitude = 2.0, unsigned seed = 1);
CornerShape noisy_triangle(int size = 512, double amplitude = 2.0, unsigned seed = 2);
CornerShape noisy_l_shape(int size = 512, double amplitude = 2.0, unsigned seed = 3);
CornerShape noisy_circle(int size = 512, double amplitude = 2.0, unsigned seed = 4);

/// Distance (px) from p to the nearest of the contours' segments.
double distance_to_contours(Point2 p, const std::vector<Contour>& contours);

/// How far the output is from the clean shape, sampling the contours every 0.5 px.
struct ShapeDeviation {
  double side_max = 0.0;    // polygons: largest distance to the polygon of samples farther than `exclude` from every corner
  double mean = 0.0;        // mean distance of all samples to the clean outline
  double max = 0.0;         // largest distance of any sample
  std::vector<double> corner;  // polygons: distance of each clean corner to the contours
};
ShapeDeviation measure(const CornerShape& shape, const std::vector<Contour>& contours, double exclude_px);

}  // namespace curvesmooth::synthetic
