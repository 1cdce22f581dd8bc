#include "synthetic/corner_shapes.hpp"

#include <curvesmooth/render.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace curvesmooth::synthetic {

namespace {

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

double ring_distance(Point2 p, const Ring& ring) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < ring.size(); ++k) d = std::min(d, segment_distance(p, ring[k], ring[(k + 1) % ring.size()]));
  return d;
}

CornerShape make(std::string name, const Ring& clean_outline, std::vector<Point2> polygon, Point2 centre,
                 double radius, int size, double amplitude, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Ring noisy;
  for (const Point2& p : clean_outline) {
    const double dx = p.x - centre.x, dy = p.y - centre.y, r = std::hypot(dx, dy);
    const double moved = (r + noise(random)) / r;
    noisy.push_back({centre.x + moved * dx, centre.y + moved * dy});
  }
  CornerShape shape{std::move(name), std::move(polygon), centre, radius, {}};
  shape.mask = rasterize({Contour{noisy, false, -1}}, cv::Size(size, size));
  return shape;
}

CornerShape noisy_polygon(std::string name, std::vector<Point2> corners, int size, double amplitude, unsigned seed) {
  Ring outline;
  Point2 centre;
  for (const Point2& c : corners) centre.x += c.x / corners.size(), centre.y += c.y / corners.size();
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Point2 a = corners[k], b = corners[(k + 1) % corners.size()];
    const int steps = std::max(1, static_cast<int>(std::lround(std::hypot(b.x - a.x, b.y - a.y) / 2.0)));
    for (int s = 0; s < steps; ++s)
      outline.push_back({a.x + (b.x - a.x) * s / steps, a.y + (b.y - a.y) * s / steps});
  }
  return make(std::move(name), outline, std::move(corners), centre, 0.0, size, amplitude, seed);
}

}  // namespace

// Shapes are given for 512 px and scaled to `size`.
CornerShape noisy_square(int size, double amplitude, unsigned seed) {
  const double s = size / 512.0;
  return noisy_polygon("square", {{128 * s, 128 * s}, {384 * s, 128 * s}, {384 * s, 384 * s}, {128 * s, 384 * s}},
                       size, amplitude, seed);
}

CornerShape noisy_triangle(int size, double amplitude, unsigned seed) {
  const double s = size / 512.0, side = 340.0, top = 420.0 - side * std::sqrt(3.0) / 2.0;  // equilateral, 60 degrees
  return noisy_polygon("triangle", {{(256 - side / 2) * s, 420 * s}, {256 * s, top * s}, {(256 + side / 2) * s, 420 * s}},
                       size, amplitude, seed);
}

CornerShape noisy_l_shape(int size, double amplitude, unsigned seed) {
  const double s = size / 512.0;  // the inner (concave) corner is (272, 272)
  return noisy_polygon(
      "l_shape",
      {{112 * s, 112 * s}, {272 * s, 112 * s}, {272 * s, 272 * s}, {400 * s, 272 * s}, {400 * s, 400 * s}, {112 * s, 400 * s}},
      size, amplitude, seed);
}

CornerShape noisy_circle(int size, double amplitude, unsigned seed) {
  const Point2 centre{size / 2.0, size / 2.0};
  const double r = 160.0 * size / 512.0;
  Ring outline;
  const int count = static_cast<int>(std::lround(2 * M_PI * r / 2.0));
  for (int k = 0; k < count; ++k)
    outline.push_back({centre.x + r * std::cos(2 * M_PI * k / count), centre.y + r * std::sin(2 * M_PI * k / count)});
  return make("circle", outline, {}, centre, r, size, amplitude, seed);
}

double distance_to_contours(Point2 p, const std::vector<Contour>& contours) {
  double d = std::numeric_limits<double>::infinity();
  for (const Contour& c : contours) d = std::min(d, ring_distance(p, c.points));
  return d;
}

ShapeDeviation measure(const CornerShape& shape, const std::vector<Contour>& contours, double exclude_px) {
  ShapeDeviation out;
  double sum = 0.0;
  long count = 0;
  for (const Contour& contour : contours) {
    const Ring& ring = contour.points;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Point2 a = ring[k], b = ring[(k + 1) % ring.size()];
      const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.5)));
      for (int s = 0; s < steps; ++s) {
        const Point2 p{a.x + (b.x - a.x) * s / steps, a.y + (b.y - a.y) * s / steps};
        double d;
        bool near_corner = false;
        if (shape.polygon.empty()) {
          d = std::abs(std::hypot(p.x - shape.centre.x, p.y - shape.centre.y) - shape.radius);
        } else {
          d = ring_distance(p, shape.polygon);
          for (const Point2& c : shape.polygon) near_corner |= std::hypot(p.x - c.x, p.y - c.y) < exclude_px;
          if (!near_corner) out.side_max = std::max(out.side_max, d);
        }
        out.max = std::max(out.max, d);
        sum += d, ++count;
      }
    }
  }
  out.mean = count > 0 ? sum / count : 0.0;
  for (const Point2& c : shape.polygon) out.corner.push_back(distance_to_contours(c, contours));
  return out;
}

}  // namespace curvesmooth::synthetic
