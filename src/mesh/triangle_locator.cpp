#include "mesh/triangle_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvesmooth {

TriangleLocator::TriangleLocator(const FlatMesh& mesh) : mesh_(mesh) {
  const double side = std::sqrt(mesh.width * mesh.height / std::max(1, mesh.triangle_count()));
  columns_ = std::max(1, static_cast<int>(std::ceil(mesh.width / side)));
  rows_ = std::max(1, static_cast<int>(std::ceil(mesh.height / side)));
  cell_w_ = mesh.width / columns_;
  cell_h_ = mesh.height / rows_;
  auto cell_range = [&](int t, int& c0, int& c1, int& r0, int& r1) {
    const TriangleVertices& v = mesh.triangle[t];
    const Vec2 a = mesh.point[v[0]], b = mesh.point[v[1]], c = mesh.point[v[2]];
    c0 = std::clamp(static_cast<int>(std::min({a.x, b.x, c.x}) / cell_w_), 0, columns_ - 1);
    c1 = std::clamp(static_cast<int>(std::max({a.x, b.x, c.x}) / cell_w_), 0, columns_ - 1);
    r0 = std::clamp(static_cast<int>(std::min({a.y, b.y, c.y}) / cell_h_), 0, rows_ - 1);
    r1 = std::clamp(static_cast<int>(std::max({a.y, b.y, c.y}) / cell_h_), 0, rows_ - 1);
  };
  // Two passes (count, then fill) build the bucket lists without per-bucket vectors.
  first_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    int c0, c1, r0, r1;
    cell_range(t, c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) ++first_[static_cast<std::size_t>(r) * columns_ + c + 1];
  }
  for (std::size_t k = 1; k < first_.size(); ++k) first_[k] += first_[k - 1];
  triangle_.resize(first_.back());
  std::vector<int> fill(first_.begin(), first_.end() - 1);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    int c0, c1, r0, r1;
    cell_range(t, c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) triangle_[fill[static_cast<std::size_t>(r) * columns_ + c]++] = t;
  }
}

int TriangleLocator::locate(Vec2 p, std::array<double, 3>& weight) const {
  const int c = static_cast<int>(std::floor(p.x / cell_w_)), r = static_cast<int>(std::floor(p.y / cell_h_));
  if (c < -1 || r < -1 || c > columns_ || r > rows_) return -1;
  const std::size_t bucket = static_cast<std::size_t>(std::clamp(r, 0, rows_ - 1)) * columns_ + std::clamp(c, 0, columns_ - 1);
  int best = -1;
  double best_margin = -std::numeric_limits<double>::infinity();
  for (int k = first_[bucket]; k < first_[bucket + 1]; ++k) {
    const int t = triangle_[k];
    const TriangleVertices& v = mesh_.triangle[t];
    const Vec2 a = mesh_.point[v[0]], b = mesh_.point[v[1]], q = mesh_.point[v[2]];
    const double twice_area = 2.0 * mesh_.area[t];
    const double wa = cross(b - p, q - p) / twice_area;
    const double wb = cross(q - p, a - p) / twice_area;
    const double wc = 1.0 - wa - wb;
    const double margin = std::min({wa, wb, wc});
    if (margin > best_margin) {
      best_margin = margin;
      best = t;
      weight = {wa, wb, wc};
      if (margin >= 0.0) break;  // inside (or on the boundary of) this triangle
    }
  }
  if (best >= 0 && best_margin < 0.0) {
    // Round-off outside: clamp to the triangle and renormalize.
    for (double& w : weight) w = std::max(w, 0.0);
    const double sum = weight[0] + weight[1] + weight[2];
    for (double& w : weight) w /= sum;
  }
  return best;
}

double TriangleLocator::interpolate(Vec2 p, const std::vector<double>& values) const {
  std::array<double, 3> weight{};
  const int t = locate(p, weight);
  if (t < 0) return std::numeric_limits<double>::quiet_NaN();
  const TriangleVertices& v = mesh_.triangle[t];
  return weight[0] * values[v[0]] + weight[1] * values[v[1]] + weight[2] * values[v[2]];
}

}  // namespace curvesmooth
