#include "bench/paper/gallery.hpp"

#include "bench/paper/runs.hpp"

#include <curvesmooth/render.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

namespace curvesmooth::bench {

void write_gallery(const Experiment& e, const LevelSetSolution& ours, const std::string& dir) {
  const int s = e.gallery_scale;
  const double px = std::max(e.mask.cols, e.mask.rows);
  cv::Mat grey;
  cv::resize(e.mask, grey, cv::Size(e.mask.cols * s, e.mask.rows * s), 0, 0, cv::INTER_NEAREST);
  grey = grey * 0.4;
  cv::Mat canvas, mesh_layer(grey.size(), CV_8UC3, cv::Scalar::all(0));
  cv::cvtColor(grey, canvas, cv::COLOR_GRAY2BGR);
  // The final adaptive mesh, faint: each edge once per triangle side (shared edges drawn twice is harmless).
  constexpr int kShift = 4;
  const double unit = (1 << kShift) * px * s;
  auto at = [&](Vec2 p) {
    return cv::Point(static_cast<int>(std::lround(p.x * unit - 0.5 * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * unit - 0.5 * (1 << kShift))));
  };
  for (const TriangleVertices& t : ours.mesh.triangle)
    for (int k = 0; k < 3; ++k)
      cv::line(mesh_layer, at(ours.mesh.point[t[k]]), at(ours.mesh.point[t[(k + 1) % 3]]), cv::Scalar::all(255), 1,
               cv::LINE_8, kShift);
  canvas += 0.18 * mesh_layer;
  OverlayStyle style;
  style.thickness_px = s;
  const cv::Mat overlay = draw_overlay(canvas, contours_of(scaled(e.noisy, px * s)),
                                       contours_of(zero_curves_px(ours, px * s)), style);
  const std::string path = dir + "/" + e.name + ".png";
  if (!cv::imwrite(path, overlay, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    std::fprintf(stderr, "bench_paper: cannot write %s\n", path.c_str());
}

}  // namespace curvesmooth::bench
