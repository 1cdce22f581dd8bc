#include <curvesmooth/errors.hpp>
#include <curvesmooth/simplify.hpp>

#include "geometry/simplify_rings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace curvesmooth {

namespace {

double cross3(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Orientation sign with a relative tolerance: nearly collinear counts as collinear, which makes
// segments_meet report "touching" and so errs towards refusing a simplification step.
int orientation(const Point2& a, const Point2& b, const Point2& c) {
  const double o = cross3(a, b, c);
  const double scale = (std::abs(b.x - a.x) + std::abs(b.y - a.y)) * (std::abs(c.x - a.x) + std::abs(c.y - a.y));
  if (std::abs(o) <= 1e-12 * scale) return 0;
  return o > 0 ? 1 : -1;
}

bool in_box(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// True when the closed segments ab and cd share at least one point.
bool segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && in_box(a, b, c)) || (o2 == 0 && in_box(a, b, d)) || (o3 == 0 && in_box(c, d, a)) ||
         (o4 == 0 && in_box(c, d, b));
}

// Edge a -> b folds back over its neighbour b -> c (collinear, pointing back).
bool folds_back(const Point2& a, const Point2& b, const Point2& c) {
  return orientation(a, b, c) == 0 && (a.x - b.x) * (c.x - b.x) + (a.y - b.y) * (c.y - b.y) > 0;
}

// Uniform bucket grid over the points' bounding box. Items are ids; a segment is entered in every
// cell it passes through (column by column), a point in its own cell.
class Grid {
 public:
  Grid(const std::vector<Point2>& points, std::size_t ids) : seen_(ids, 0) {
    double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
    x0_ = y0_ = std::numeric_limits<double>::infinity();
    for (const Point2& p : points) {
      x0_ = std::min(x0_, p.x), y0_ = std::min(y0_, p.y);
      x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    if (points.empty()) x0_ = y0_ = x1 = y1 = 0.0;
    const double w = x1 - x0_, h = y1 - y0_, longest = std::max({w, h, 1e-9});
    // About one cell per point, and never more than 4096 cells along a side.
    cell_ = std::max(std::sqrt(w * h / std::max<std::size_t>(points.size(), 1)), longest / 4096.0);
    nx_ = static_cast<int>(w / cell_) + 1;
    ny_ = static_cast<int>(h / cell_) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  }

  void insert_point(const Point2& p, int id) { cells_[cell_of(column(p.x), row(p.y))].push_back(id); }
  void insert_segment(const Point2& a, const Point2& b, int id) {
    for_cells(a, b, 0.0, [&](std::vector<int>& cell) { cell.push_back(id); });
  }
  /// Ids in the cells that the segment ab, widened by pad, passes through; each id once.
  void collect(const Point2& a, const Point2& b, double pad, std::vector<int>& out) {
    out.clear();
    ++stamp_;
    for_cells(a, b, pad, [&](std::vector<int>& cell) {
      for (int id : cell)
        if (seen_[id] != stamp_) seen_[id] = stamp_, out.push_back(id);
    });
  }

 private:
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, ny_ - 1); }
  std::size_t cell_of(int c, int r) const { return static_cast<std::size_t>(r) * nx_ + c; }

  template <class F>
  void for_cells(const Point2& a, const Point2& b, double pad, F&& visit) {
    const double xa = std::min(a.x, b.x), xb = std::max(a.x, b.x);
    const int c0 = column(xa - pad), c1 = column(xb + pad);
    for (int c = c0; c <= c1; ++c) {
      // The part of the segment over this column (widened by pad), then its y-range.
      const double left = std::clamp(x0_ + c * cell_ - pad, xa, xb);
      const double right = std::clamp(x0_ + (c + 1) * cell_ + pad, xa, xb);
      double ya, yb;
      if (b.x == a.x) {
        ya = std::min(a.y, b.y), yb = std::max(a.y, b.y);
      } else {
        const double s = (b.y - a.y) / (b.x - a.x);
        const double y_left = a.y + s * (left - a.x), y_right = a.y + s * (right - a.x);
        ya = std::min(y_left, y_right), yb = std::max(y_left, y_right);
      }
      const int r0 = row(ya - pad), r1 = row(yb + pad);
      for (int r = r0; r <= r1; ++r) visit(cells_[cell_of(c, r)]);
    }
  }

  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

// All rings flattened into one array of points with global ids and a doubly linked list per ring.
struct RingSet {
  std::vector<Point2> point;
  std::vector<int> ring_of, next, prev;
  std::vector<int> offset;  // per ring: global id of its first point; offset.back() = total
  std::vector<std::uint8_t> alive;

  explicit RingSet(const std::vector<Contour>& contours) {
    offset.push_back(0);
    for (std::size_t r = 0; r < contours.size(); ++r) {
      const int n = static_cast<int>(contours[r].points.size());
      const int first = offset.back();
      for (int k = 0; k < n; ++k) {
        point.push_back(contours[r].points[k]);
        ring_of.push_back(static_cast<int>(r));
        next.push_back(first + (k + 1) % n);
        prev.push_back(first + (k + n - 1) % n);
      }
      offset.push_back(first + n);
    }
    alive.assign(point.size(), 1);
  }
  int size(int ring) const { return offset[ring + 1] - offset[ring]; }
};

std::string format_point(const Point2& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

bool point_in_ring(const Point2& p, const Ring& ring) {
  bool odd = false;
  for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
    const Point2 &u = ring[k], &v = ring[j];
    if ((u.y > p.y) != (v.y > p.y) && p.x < u.x + (p.y - u.y) / (v.y - u.y) * (v.x - u.x)) odd = !odd;
  }
  return odd;
}

void check_tolerance(double tolerance_px) {
  if (!std::isfinite(tolerance_px) || tolerance_px < 0.0) {
    std::ostringstream message;
    message << "simplify tolerance must be finite and >= 0, got " << tolerance_px;
    throw InvalidInput(message.str());
  }
}

}  // namespace

std::vector<Contour> simplify(const std::vector<Contour>& contours, double tolerance_px) {
  check_tolerance(tolerance_px);
  if (tolerance_px == 0.0 || contours.empty()) return contours;
  std::vector<Ring> rings;
  rings.reserve(contours.size());
  for (const Contour& contour : contours) rings.push_back(contour.points);
  std::vector<Ring> simple = simplify_rings(rings, tolerance_px);
  std::vector<Contour> result = contours;
  for (std::size_t r = 0; r < result.size(); ++r) result[r].points = std::move(simple[r]);
  return result;
}

LabelResult simplify(const LabelResult& result, double tolerance_px) {
  check_tolerance(tolerance_px);
  if (tolerance_px == 0.0 || result.contours.empty()) return result;
  std::vector<Ring> rings;
  rings.reserve(result.contours.size());
  for (const LabelContour& labelled : result.contours) rings.push_back(labelled.contour.points);
  std::vector<Ring> simple = simplify_rings(rings, tolerance_px);
  LabelResult out = result;
  for (std::size_t r = 0; r < out.contours.size(); ++r) out.contours[r].contour.points = std::move(simple[r]);
  return out;
}

std::string validity_problem(const std::vector<Contour>& contours) {
  const int count = static_cast<int>(contours.size());
  for (int r = 0; r < count; ++r) {
    const Contour& c = contours[r];
    const std::string name = "ring " + std::to_string(r);
    if (c.points.size() < 3) return name + " has " + std::to_string(c.points.size()) + " points (needs 3)";
    for (const Point2& p : c.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return name + " has a non-finite point";
    const double area = signed_area(c.points);
    if (area == 0.0) return name + " has zero area";
    if ((area < 0.0) != c.hole)
      return name + (c.hole ? " is a hole with positive area" : " is outer with negative area");
    if (c.parent < -1 || c.parent >= count || c.parent == r)
      return name + " has a bad parent " + std::to_string(c.parent);
    if (c.hole && (c.parent < 0 || contours[c.parent].hole)) return name + " is a hole outside any outer ring";
    if (!c.hole && c.parent >= 0 && !contours[c.parent].hole)
      return name + " is an outer ring whose parent is not a hole";
    if (c.parent >= 0) {
      const Point2 probe{0.5 * (c.points[0].x + c.points[1].x), 0.5 * (c.points[0].y + c.points[1].y)};
      if (!point_in_ring(probe, contours[c.parent].points))
        return name + " lies outside its parent ring " + std::to_string(c.parent);
    }
  }
  const RingSet set(contours);
  Grid grid(set.point, set.point.size());
  for (std::size_t g = 0; g < set.point.size(); ++g)
    grid.insert_segment(set.point[g], set.point[set.next[g]], static_cast<int>(g));
  std::vector<int> candidates;
  for (std::size_t g = 0; g < set.point.size(); ++g) {
    const Point2 &a = set.point[g], &b = set.point[set.next[g]];
    if (a.x == b.x && a.y == b.y)
      return "ring " + std::to_string(set.ring_of[g]) + " repeats the point " + format_point(a);
    if (folds_back(set.point[set.prev[g]], a, b))
      return "ring " + std::to_string(set.ring_of[g]) + " folds back on itself at " + format_point(a);
    grid.collect(a, b, 0.0, candidates);
    for (int h : candidates) {
      if (h == static_cast<int>(g) || h == set.next[g] || h == set.prev[g]) continue;
      if (segments_meet(a, b, set.point[h], set.point[set.next[h]])) {
        const int r = set.ring_of[g], s = set.ring_of[h];
        return r == s ? "ring " + std::to_string(r) + " intersects itself near " + format_point(a)
                      : "rings " + std::to_string(r) + " and " + std::to_string(s) + " meet near " + format_point(a);
      }
    }
  }
  return "";
}

}  // namespace curvesmooth
