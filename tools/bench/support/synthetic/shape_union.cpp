#include "synthetic/shape_union.hpp"

// Boost 1.74's rescale policy trips GCC 12's -Wmaybe-uninitialized inside its own templates; not ours to fix.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

namespace curvesmooth::synthetic {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point, /*ClockWise=*/false, /*Closed=*/false>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;

namespace {

Polyline to_ring(const Polygon::ring_type& ring) {
  Polyline out;
  for (const Point& p : ring) out.push_back({p.x(), p.y()});
  return out;
}

}  // namespace

std::vector<Polyline> union_outline(const std::vector<Polyline>& pieces) {
  MultiPolygon all;
  for (const Polyline& piece : pieces) {
    Polygon polygon;
    for (const Vec2& p : piece) polygon.outer().push_back(Point(p.x, p.y));
    bg::correct(polygon);  // orientation as the type says, so the union reads it as an outer ring
    MultiPolygon joined;
    bg::union_(all, polygon, joined);
    all = std::move(joined);
  }
  std::vector<Polyline> rings;
  for (const Polygon& polygon : all) {
    rings.push_back(to_ring(polygon.outer()));
    for (const auto& hole : polygon.inners()) rings.push_back(to_ring(hole));
  }
  return rings;
}

}  // namespace curvesmooth::synthetic

#pragma GCC diagnostic pop
