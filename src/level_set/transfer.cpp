#include "level_set/transfer.hpp"

#include <curvesmooth/errors.hpp>

namespace curvesmooth {

std::vector<double> transfer_p1(const Delaunay& old_triangulation, const std::vector<double>& old_values,
                                const std::vector<Vec2>& points) {
  std::vector<double> values(points.size());
  Delaunay::Face_handle hint;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CgalPoint p(points[i].x, points[i].y);
    Delaunay::Locate_type type;
    int li = 0;
    Delaunay::Face_handle face = old_triangulation.locate(p, type, li, hint);
    if (type == Delaunay::VERTEX) {
      values[i] = old_values[face->vertex(li)->info().index];
      hint = face;
      continue;
    }
    if (type == Delaunay::EDGE && old_triangulation.is_infinite(face)) face = face->neighbor(li);
    if (type == Delaunay::OUTSIDE_CONVEX_HULL || type == Delaunay::OUTSIDE_AFFINE_HULL ||
        old_triangulation.is_infinite(face)) {
      // Only round-off can put a point of the rectangle outside it: take the nearest old vertex.
      values[i] = old_values[old_triangulation.nearest_vertex(p)->info().index];
      continue;
    }
    hint = face;
    const CgalPoint& a = face->vertex(0)->point();
    const CgalPoint& b = face->vertex(1)->point();
    const CgalPoint& c = face->vertex(2)->point();
    const double twice_area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    const double wa = ((b.x() - p.x()) * (c.y() - p.y()) - (b.y() - p.y()) * (c.x() - p.x())) / twice_area;
    const double wb = ((c.x() - p.x()) * (a.y() - p.y()) - (c.y() - p.y()) * (a.x() - p.x())) / twice_area;
    const double wc = 1.0 - wa - wb;
    values[i] = wa * old_values[face->vertex(0)->info().index] + wb * old_values[face->vertex(1)->info().index] +
                wc * old_values[face->vertex(2)->info().index];
  }
  return values;
}

}  // namespace curvesmooth
