#include "geometry/simplify_rings.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

namespace curvesmooth {

namespace {

namespace PS = CGAL::Polyline_simplification_2;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = PS::Vertex_base_2<Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Structure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Structure, CGAL::Exact_predicates_tag>;
using Triangulation = CGAL::Constrained_triangulation_plus_2<Delaunay>;

}  // namespace

std::vector<Ring> simplify_rings(const std::vector<Ring>& rings, double tolerance_px) {
  Triangulation triangulation;
  std::vector<Triangulation::Constraint_id> ids;
  std::vector<bool> inserted;
  ids.reserve(rings.size());
  for (const Ring& ring : rings) {
    std::vector<Kernel::Point_2> points;
    points.reserve(ring.size());
    for (const Point2& p : ring) points.emplace_back(p.x, p.y);
    const bool simplifiable = ring.size() >= 4;  // a triangle stays as it is
    inserted.push_back(simplifiable);
    ids.push_back(simplifiable ? triangulation.insert_constraint(points.begin(), points.end(), true)
                               : Triangulation::Constraint_id());
  }
  PS::simplify(triangulation, PS::Squared_distance_cost(), PS::Stop_above_cost_threshold(tolerance_px * tolerance_px));
  std::vector<Ring> result;
  result.reserve(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (!inserted[r]) {
      result.push_back(rings[r]);
      continue;
    }
    Ring ring;
    for (auto it = triangulation.points_in_constraint_begin(ids[r]); it != triangulation.points_in_constraint_end(ids[r]);
         ++it)
      ring.push_back({it->x(), it->y()});
    if (ring.size() > 1 && ring.front().x == ring.back().x && ring.front().y == ring.back().y) ring.pop_back();
    result.push_back(ring.size() >= 3 ? std::move(ring) : rings[r]);
  }
  return result;
}

}  // namespace curvesmooth
