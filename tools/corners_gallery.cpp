// Corner keeping (issue 6): smooths the noisy square, triangle, L-shape and circle at 512 px with
// corners off and on, at the default radius and at radius 30 px; prints the distances to the clean
// shapes and, given an output folder, writes overlays <folder>/corners_<shape>_r<R>.png
// (left: corners off, right: corners on; input boundary orange-red, smoothed cyan) and 4x close-ups
// of one corner, <folder>/corners_<shape>_r<R>_zoom.png. "side max" is the largest distance to the clean
// polygon of output points farther than 5 px (15 px) from every corner.
//   corners_gallery [folder] [radius,radius,...]   (noise amplitude: CORNERS_GALLERY_NOISE px, default 1.5 as in tests/corners_test.cpp)
#include "synthetic/corner_shapes.hpp"

#include <curvesmooth/render.hpp>
#include <curvesmooth/smooth.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace curvesmooth;

int main(int argc, char** argv) {
  const std::string folder = argc > 1 ? argv[1] : "";
  std::vector<double> radii{4.0, 30.0};  // the former default radius and a large one
  if (argc > 2) {
    radii.clear();
    std::stringstream list(argv[2]);
    for (std::string item; std::getline(list, item, ',');) radii.push_back(std::stod(item));
  }
  const double noise = std::getenv("CORNERS_GALLERY_NOISE") ? std::atof(std::getenv("CORNERS_GALLERY_NOISE")) : 1.5;
  const std::vector<synthetic::CornerShape> shapes{synthetic::noisy_square(512, noise), synthetic::noisy_triangle(512, noise),
                                                   synthetic::noisy_l_shape(512, noise), synthetic::noisy_circle(512, noise)};
  std::printf("| shape | radius px | corners | corner distances px | side max px (> 5 px / > 15 px from corners) | mean px | max px | vertices | s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const synthetic::CornerShape& shape : shapes) {
    for (double radius : radii) {
      cv::Mat panels[2], zooms[2];
      for (int on = 0; on < 2; ++on) {
        Options options;
        options.radius_px = radius;
        options.corners = on == 1;
        const Result result = smooth(shape.mask, options);
        const synthetic::ShapeDeviation d = synthetic::measure(shape, result.contours, 5.0);
        const synthetic::ShapeDeviation far = synthetic::measure(shape, result.contours, 15.0);
        std::string corner;
        for (double c : d.corner) corner += (corner.empty() ? "" : " / ") + std::to_string(c).substr(0, 4);
        std::printf("| %s | %g | %s | %s | %.2f / %.2f | %.3f | %.2f | %d | %.1f |\n", shape.name.c_str(), radius,
                    on ? "on" : "off", corner.empty() ? "-" : corner.c_str(), d.side_max, far.side_max, d.mean, d.max,
                    result.report.vertices, result.report.seconds);
        if (std::getenv("CORNERS_GALLERY_CYCLES"))
          for (const CycleStats& c : result.report.cycles)
            std::printf("    cycle: %d vertices, min size %.2g, energy %.6f, %ld steps, %.2f s solve, %.2f s remesh\n",
                        c.vertices, c.min_size, c.energy, c.steps, c.solve_seconds, c.remesh_seconds);
        std::fflush(stdout);
        if (!folder.empty()) {
          OverlayStyle style;
          style.image_gain = 0.4;
          panels[on] = draw_overlay(shape.mask, mask_contours(shape.mask), result.contours, style);
          cv::putText(panels[on], on ? "--corners" : "default", {12, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8,
                      cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
          // Close-up: 64 px around the square's first corner, the triangle's apex, the L's inner corner.
          const Point2 at = shape.polygon.empty() ? Point2{shape.centre.x, shape.centre.y - shape.radius}
                                                  : shape.polygon[shape.name == "square" ? 0 : shape.name == "triangle" ? 1 : 2];
          style.scale = 4;
          style.thickness_px = 2;
          const cv::Mat big = draw_overlay(shape.mask, mask_contours(shape.mask), result.contours, style);
          const int x0 = std::clamp(static_cast<int>(at.x) - 32, 0, shape.mask.cols - 64);
          const int y0 = std::clamp(static_cast<int>(at.y) - 32, 0, shape.mask.rows - 64);
          zooms[on] = big(cv::Rect(4 * x0, 4 * y0, 256, 256)).clone();
          cv::putText(zooms[on], on ? "--corners" : "default", {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
                      cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        }
      }
      if (!folder.empty()) {
        cv::Mat both;
        cv::hconcat(panels[0], panels[1], both);
        char name[256];
        std::snprintf(name, sizeof name, "%s/corners_%s_r%g.png", folder.c_str(), shape.name.c_str(), radius);
        cv::imwrite(name, both);
        cv::hconcat(zooms[0], zooms[1], both);
        std::snprintf(name, sizeof name, "%s/corners_%s_r%g_zoom.png", folder.c_str(), shape.name.c_str(), radius);
        cv::imwrite(name, both);
      }
    }
  }
  return 0;
}
