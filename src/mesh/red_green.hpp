#pragma once
#include "mesh/flat_mesh.hpp"
#include "mesh/refine.hpp"

#include <limits>
#include <vector>

namespace curvesmooth {

/// A flat mesh with each vertex's size and exact psi0, in the mesh's vertex order.
struct GradedMesh {
  FlatMesh mesh;
  std::vector<double> size, psi0;
  bool over_budget = false;  // stopped: the splits made more than the vertex cap (the mesh is not made)
};

/// Red-green refinement of a triangle mesh to the sizes its vertices carry, without a triangulation library
/// (docs/SPEC.md section 5, "The first mesh"): a triangle whose edges are all longer than sqrt(2) of their sizes (the
/// normalized length REFINE splits at) times its shortest-to-longest side ratio is split into four by its edges'
/// midpoints (red), pass after pass, each pass's new midpoints getting their psi0 and size from `field` at once; a
/// triangle is split before any of its neighbours would be two levels finer than it (1-irregular), and at the end
/// each leaf is closed around the midpoints its finer neighbours put on its edges (green: into 2 or 3 triangles, by
/// the shorter diagonal). The points are the coarse mesh's halved 2^k times, as REFINE's midpoint splits make them,
/// and the mesh conforms. In canonical_flat_mesh's order (mesh/triangulation.hpp), as flatten() gives it. Stops, with
/// over_budget, once the vertices are more than vertex_cap.
/// \pre coarse's triangles are counter-clockwise; size and psi0 are per coarse vertex.
GradedMesh red_green_refine(const FlatMesh& coarse, const std::vector<double>& size, const std::vector<double>& psi0,
                            const SizeField& field, double vertex_cap = std::numeric_limits<double>::infinity());

/// The vertex count the sizes ask for, as the adaptive loop's budget reads it (SPEC.md section 5, "Vertex
/// budget"), with each vertex's density over a third of each of its triangles.
double vertices_asked_for(const FlatMesh& mesh, const std::vector<double>& size);

}  // namespace curvesmooth
