#include "solve/first_mesh.hpp"

#include "mesh/red_green.hpp"
#include "mesh/triangulation.hpp"

#include <algorithm>
#include <cmath>

namespace curvesmooth {

FirstMesh graded_first_mesh(const SignedDistance& psi, double width, double height, double h0, const GradingRule& rule,
                            double max_vertices) {
  // A coarse vertex's own size is the mean length of its edges (SPEC.md section 5); psi0 is exact at each.
  FirstMesh coarse{uniform_flat_mesh(width, height, h0), {}, {}, 0.0};
  coarse.size = mean_edge_length(coarse.mesh);
  coarse.psi0 = psi.evaluate(coarse.mesh.point);
  double scale = 1.0;
  for (; rule.finest.fine * scale < h0; scale *= 2.0) {
    const FinestSize finest = rule.finest.scaled(scale);
    auto size_at = [&](double psi0, double own, Vec2 point) {
      const double floor = finest.at(point);
      return std::min(own, std::max(floor, rule.slope * (std::abs(psi0) - rule.margin * floor)));
    };
    std::vector<double> size(coarse.size.size());
    for (std::size_t i = 0; i < size.size(); ++i) size[i] = size_at(coarse.psi0[i], coarse.size[i], coarse.mesh.point[i]);
    const SizeField field = [&](const std::vector<Vec2>& point, std::vector<double>& psi0, std::vector<double>& made) {
      psi0 = psi.evaluate(point);
      made.resize(point.size());
      for (std::size_t k = 0; k < point.size(); ++k) made[k] = size_at(psi0[k], h0, point[k]);
    };
    // The splits stop at twice the budget, which the sizes' estimate then reads exactly.
    GradedMesh graded = red_green_refine(coarse.mesh, size, coarse.psi0, field, 2.0 * max_vertices);
    if (!graded.over_budget && vertices_asked_for(graded.mesh, graded.size) <= max_vertices)
      return FirstMesh{std::move(graded.mesh), std::move(graded.size), std::move(graded.psi0), finest.fine};
  }
  coarse.floor = rule.finest.fine * scale;
  return coarse;  // nothing finer fits the budget: the coarse mesh
}

}  // namespace curvesmooth
