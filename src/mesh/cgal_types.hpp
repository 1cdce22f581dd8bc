#pragma once
// The only place that names CGAL types for the mesh. Exact predicates keep every orientation and
// in-circle test right; constructions (midpoints) are plain doubles.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <limits>

namespace curvesmooth {

/// Per-vertex data carried by the triangulation.
struct VertexInfo {
  int index = -1;     // position in the FlatMesh arrays after flatten()
  double size = 0.0;  // target edge length at this vertex (adaptive loop)
  double psi0 = std::numeric_limits<double>::quiet_NaN();  // exact signed distance; NaN = not yet computed
  // refine_to_sizes' bookkeeping: put back after a contraction, so never contracted again in this refinement;
  // and whether the vertex has edges the next split pass, or contraction pass, has not looked at yet.
  bool kept = false;
  bool unseen_by_split = false;
  bool unseen_by_contraction = false;
  double refined_size = std::numeric_limits<double>::quiet_NaN();  // the size the last refinement met (NaN: none)
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using TriangulationData = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, TriangulationData>;

}  // namespace curvesmooth
