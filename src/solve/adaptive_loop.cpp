#include "corners/corners.hpp"
#include "level_set/energy.hpp"
#include "level_set/transfer.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/refine.hpp"
#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"
#include "solve/first_mesh.hpp"
#include "solve/lambda_field.hpp"
#include "solve/solve_cycle.hpp"
#include "seconds_since.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace curvesmooth {

namespace {

// psi0 per vertex in flat order: the value each vertex carries, computed exactly (never
// interpolated, SPEC.md section 4) for the vertices that do not have one yet.
std::vector<double> exact_psi0(Delaunay& triangulation, const FlatMesh& mesh, const SignedDistance& psi) {
  std::vector<Delaunay::Vertex_handle> vertex(mesh.vertex_count());
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v)
    vertex[v->info().index] = v;
  std::vector<int> missing;
  std::vector<Vec2> missing_point;
  for (int i = 0; i < mesh.vertex_count(); ++i)
    if (std::isnan(vertex[i]->info().psi0)) missing.push_back(i), missing_point.push_back(mesh.point[i]);
  const std::vector<double> computed = psi.evaluate(missing_point);
  for (std::size_t k = 0; k < missing.size(); ++k) vertex[missing[k]]->info().psi0 = computed[k];
  std::vector<double> psi0(mesh.vertex_count());
  for (int i = 0; i < mesh.vertex_count(); ++i) psi0[i] = vertex[i]->info().psi0;
  return psi0;
}

// Per vertex, the distance to the nearest curve the mesh must resolve: the data's boundary (|psi0|, exact
// at every vertex, so no component of the data can hide between coarse vertices) and phi's zero level set.
std::vector<double> band_distance(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0) {
  std::vector<double> data_distance(psi0.size());
  for (std::size_t i = 0; i < psi0.size(); ++i) data_distance[i] = std::abs(psi0[i]);
  return distance_to_zero_set_within(mesh, phi, data_distance);  // the minimum of the two
}

// Whether a vertex of the band (band_distance < band_factor * size, what halve_sizes_in_band halves) is coarser than
// slack times the larger of `at_least` and its finest size: all the loop's stop tests read. Only the vertices above
// that are looked at; the distance to phi's zero set is searched only within band_factor * size, and only where
// |psi0| does not place the vertex in the band already. The vertices at the finest size, most of a graded mesh, are
// not searched at all.
bool band_coarser_than_finest(const FlatMesh& mesh, const std::vector<double>& phi, const std::vector<double>& psi0,
                              const std::vector<double>& size, double band_factor, const FinestSize& finest,
                              double slack, double at_least) {
  std::vector<int> vertex;
  std::vector<double> reach;
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    if (size[i] <= slack * std::max(at_least, finest.at(mesh.point[i]))) continue;
    if (std::abs(psi0[i]) < band_factor * size[i]) return true;
    vertex.push_back(i), reach.push_back(band_factor * size[i]);
  }
  const std::vector<double> distance = distance_to_zero_set_at(mesh, phi, vertex, reach);
  for (std::size_t k = 0; k < vertex.size(); ++k)
    if (distance[k] < reach[k]) return true;
  return false;
}

// The mesh of the adaptive loop: the flat mesh that is solved on, with phi and psi0 on it, and the CGAL
// triangulation that is changed. The first mesh is made without one (mesh/red_green.hpp); the triangulation is
// made from its points only when a refinement asks for it, since most runs stop after the first solve.
class AdaptiveMesh {
 public:
  AdaptiveMesh(const SignedDistance& psi, double width, double height, FirstMesh first, LevelSetSolution& solution)
      : psi_(psi), width_(width), height_(height), first_size_(std::move(first.size)), solution_(solution) {
    solution_.mesh = std::move(first.mesh);
    solution_.psi0 = std::move(first.psi0);
    solution_.phi = solution_.psi0;
  }

  std::vector<double> sizes() const {
    if (!made_) return first_size_;
    std::vector<double> size(solution_.mesh.vertex_count());
    for (auto v = triangulation_.finite_vertices_begin(); v != triangulation_.finite_vertices_end(); ++v)
      size[v->info().index] = v->info().size;
    return size;
  }

  std::vector<Vec2> dual;  // the solver's dual variable on the current mesh (empty before the first solve)

  enum class Refined { Changed, Unchanged, OverBudget };

  // MODIFY and REFINE to the given sizes, then carry phi over by P1 interpolation and compute psi0 exactly at
  // new vertices. Unchanged: the sizes are within sqrt(2) of the mesh. OverBudget: the sizes ask for more than
  // max_vertices (estimated as the integral of the vertex density 2 / (sqrt(3) size^2) of an equilateral mesh),
  // and nothing is done.
  Refined refine_to(std::vector<double> size, double gradation, double max_vertices) {
    limit_gradation(solution_.mesh, size, gradation);
    double expected = 0.0;
    for (int i = 0; i < solution_.mesh.vertex_count(); ++i)
      expected += equilateral_vertices(solution_.mesh.dual_area[i], size[i]);
    if (expected > max_vertices) return Refined::OverBudget;
    make_triangulation();
    for (auto v = triangulation_.finite_vertices_begin(); v != triangulation_.finite_vertices_end(); ++v)
      v->info().size = size[v->info().index];
    const RefineStats refined = refine_to_sizes(triangulation_, width_, height_);
    if (refined.splits == 0 && refined.removals == 0) return Refined::Unchanged;
    FlatMesh previous = std::move(solution_.mesh);
    solution_.mesh = flatten(triangulation_, width_, height_);
    const TriangleLocator locator(previous);
    solution_.phi = transfer_p1(locator, solution_.phi, solution_.mesh.point);
    if (!dual.empty()) dual = transfer_per_triangle(locator, dual, solution_.mesh);
    solution_.psi0 = exact_psi0(triangulation_, solution_.mesh, psi_);
    return Refined::Changed;
  }

 private:
  // The Delaunay triangulation of the flat mesh's points, each carrying its index, size and psi0 (its triangles
  // may differ from the flat mesh's: REFINE's splits and contractions keep it Delaunay).
  void make_triangulation() {
    if (made_) return;
    std::vector<std::pair<CgalPoint, VertexInfo>> points;
    points.reserve(solution_.mesh.point.size());
    for (int i = 0; i < solution_.mesh.vertex_count(); ++i) {
      VertexInfo info;
      info.index = i;
      info.size = first_size_[i];
      info.psi0 = solution_.psi0[i];
      // Settled at these sizes, as a refinement leaves its vertices: the next REFINE looks only at what SIZING
      // changed. Flagging every vertex instead had REFINE redo the first mesh's graded layers to its own rule
      // and move 3 % of its triangles, and the warm start lost: 5 cycles instead of 2 (scene-2048 at R 8 px).
      info.refined_size = first_size_[i];
      points.push_back({CgalPoint(solution_.mesh.point[i].x, solution_.mesh.point[i].y), info});
    }
    triangulation_.insert(points.begin(), points.end());
    made_ = true;
    first_size_ = std::vector<double>();
  }

  const SignedDistance& psi_;
  double width_, height_;
  std::vector<double> first_size_;  // the first mesh's sizes, until the triangulation holds them
  bool made_ = false;
  Delaunay triangulation_;
  LevelSetSolution& solution_;
};

// The automatic vertex budget: the smaller of an image term, one vertex per pixel plus budget_base (a uniform
// mesh at about a pixel: it binds on noise, where the boundary is everywhere), and a boundary term, so that the
// mesh, and the memory, follow the boundary. At the finest size the band |psi0| < band_factor * min_size holds
// 4 band_factor / sqrt(3) vertices per min_size of boundary; the graded layers around it and phi's own band
// bring that to 14 to 18 at band_factor 3 on the samples (BENCHMARKS.md, "Vertex budget"). The boundary
// term allows budget_per_band (24) band_factor per min_size, 48 at the default band factor 2 (2.7 times the
// most measured at 3), plus the same budget_base for the coarse mesh.
double automatic_vertex_budget(double boundary_length, double width, double height, double pixel, double min_size,
                               double band_factor, const AdaptiveSettings& settings) {
  const double image = width * height / (pixel * pixel) + settings.budget_base;
  const double boundary = settings.budget_per_band * band_factor * boundary_length / min_size + settings.budget_base;
  return std::min(image, boundary);
}

}  // namespace

LevelSetSolution solve_adaptive(const SignedDistance& psi, double width, double height, double pixel, double lambda,
                                const Options& options, const PixelMap& floor, const AdaptiveSettings& settings,
                                const CornerSettings& corner_settings, const RaisedRings& raised) {
  auto clock = std::chrono::steady_clock::now();
  // Never coarser than a quarter of the model's radius R = 2 / lambda (the arcs TV-L1 draws have radius R / 2), nor
  // than half of it when the polish redraws the curve (it smooths over polish_px, 4 px at the default) and lambda is
  // raised nowhere: corner keeping (issue 6) raises it anywhere the first solve finds a corner, thin parts (issue
  // 14) on the rings they belong to, which keep the quarter (docs/SPEC.md section 5, "The finest size"); though
  // never finer for it than a quarter pixel, nor coarser than a quarter of the shorter side (a band one pixel high
  // needs a mesh finer than a pixel).
  // The size asked for is min_size_px, or by default 1 px and, under the polish, an eighth of R above R = 8 px: the
  // minimizer's arcs (radius R / 2 and more) then lie within (R / 8)^2 / (4 R) = R / 256 px of their chords, the
  // 1 / 16 px of a 1 px mesh at R = 4 px (docs/SPEC.md section 5, "Smallest size").
  const bool polished = options.model == Model::Polished && options.polish_px > 0.0;
  const double radius = 2.0 / lambda;
  const bool automatic = options.min_size_px == 0.0;
  const double asked = (automatic ? settings.automatic_min_size_px : options.min_size_px) * pixel;
  const double asked_polished = automatic ? std::max(asked, settings.automatic_min_size_radius * radius) : asked;
  auto finest_bound = [&](double asked_size, double radius_share) {
    return std::min({asked_size, std::max(radius_share * radius, settings.min_size_pixel * pixel),
                     settings.min_size_side * std::min(width, height)});
  };
  const double fine_bound = finest_bound(asked, settings.raised_min_size_radius);
  const double coarse_bound = finest_bound(asked_polished, settings.min_size_radius);
  // The raised rings' region reaches as far as their minimizer's zero set may lie (R, SPEC.md section 3, "The box")
  // and the first mesh's finest band around it, with room for the grading to the coarser size.
  const double reach = radius + 2.0 * (options.band_factor + settings.grading_margin + 1.0) * coarse_bound;
  const FinestSize finest =
      !polished || options.corners ? FinestSize::uniform(fine_bound)
      : floor.empty()              ? FinestSize::uniform(coarse_bound)
                                   : finest_size_for(raised, psi.length(), fine_bound, coarse_bound, reach, width, height);
  const double min_size = finest.fine;
  // Start at min_size times a power of two (the largest not above h0), so that halving in the band
  // lands on min_size exactly instead of stalling within sqrt(2) of it.
  const double h0 = min_size * std::exp2(std::floor(std::log2(std::max(options.h0, min_size) / min_size)));
  const double max_vertices =
      options.max_vertices > 0
          ? static_cast<double>(options.max_vertices)
          : automatic_vertex_budget(psi.length(), width, height, pixel, min_size, options.band_factor, settings);
  LevelSetSolution solution;
  solution.lambda_floor = floor;
  solution.report.vertex_budget = static_cast<long>(max_vertices);
  // The first mesh is graded to the data before any solve (psi0 is exact at every vertex): every component of
  // the data is then seen by the first solve, wherever it sits and however small (issue 13), and the loop skips
  // the coarse cycles. The slope is a hair under 1 / band_factor, so that band_factor h <= |psi0| holds in
  // floating point too.
  const GradingRule rule{finest, std::min(1.0 / options.band_factor, options.gradation - 1.0) * (1.0 - 1e-12),
                         settings.grading_margin};
  FirstMesh first = graded_first_mesh(psi, width, height, h0, rule, max_vertices);
  const bool over_budget = first.floor > min_size;
  AdaptiveMesh mesh(psi, width, height, std::move(first), solution);
  double remesh_seconds = seconds_since(clock);

  SmoothReport& report = solution.report;
  report.stop = StopReason::MaxCycles;
  // Corner keeping (issue 6, src/corners): the loop first runs at the constant lambda; when it stops,
  // corners are detected on its zero level set, and a second phase of max_cycles cycles runs with
  // lambda raised towards each tip and the mesh refined there. phase_start = first cycle of the phase.
  // The corner phase stops on energy or after settings.corner_cycles (measured: its energy settles within 0.5 %
  // by its second cycle, and the solver's own tolerance keeps it from meeting energy_rel_tol).
  std::vector<Corner> corners;
  bool corners_pending = options.corners;
  int phase_start = 0;
  auto start_corner_phase = [&](int cycle) {
    if (!corners_pending) return false;
    corners_pending = false;
    corners = detect_corners(zero_contour(solution.mesh, solution.phi), pixel, lambda, corner_settings);
    if (corners.empty()) return false;
    phase_start = cycle + 1;
    report.stop = StopReason::MaxCycles;
    return true;
  };
  auto phase_end = [&] { return phase_start + (corners.empty() ? options.max_cycles : settings.corner_cycles); };
  for (int cycle = 0; cycle < phase_end(); ++cycle) {
    const std::vector<double> field =
        lambda_field(solution.mesh.point, corners, lambda, pixel, floor, corner_settings);  // issues 6, 14
    CycleStats stats = solve_on_mesh(solution.mesh, solution.psi0, field, solution.phi, options, &mesh.dual);
    stats.remesh_seconds = remesh_seconds;
    report.cycles.push_back(stats);

    // SIZING on the solved mesh: the band of the data's boundary and of phi's zero set.
    clock = std::chrono::steady_clock::now();
    std::vector<double> size = mesh.sizes();
    const bool at_finest = !band_coarser_than_finest(solution.mesh, solution.phi, solution.psi0, size,
                                                     options.band_factor, finest, settings.size_slack, 0.0);
    // The energy test counts only once all of the band resolves the data, at a pixel or the finest size
    // allowed: two coarse meshes can give the same energy by chance (a 1024 px mask stopped at a
    // 14 px mesh that way, with a wedge across the background where one triangle spanned it).
    if (cycle > phase_start && (at_finest || !band_coarser_than_finest(solution.mesh, solution.phi, solution.psi0, size,
                                                                       options.band_factor, finest,
                                                                       settings.size_slack, pixel))) {
      const double previous = report.cycles[cycle - 1].energy;
      if (std::abs(stats.energy - previous) < options.energy_rel_tol * std::abs(previous)) {
        report.stop = StopReason::Converged;
        if (!start_corner_phase(cycle)) break;
      }
    }
    if (cycle + 1 == phase_end() && !start_corner_phase(cycle)) break;
    if (at_finest && corners.empty() &&
        !start_corner_phase(cycle)) {  // issue 6: the corner phase has its own cycle cap
      report.stop = StopReason::MinSize;  // all of the band is already at the smallest size allowed
      break;
    }
    // SIZING proper, now that the loop refines: the band's vertices keep half their size.
    halve_sizes_in_band(size, band_distance(solution.mesh, solution.phi, solution.psi0), options.band_factor, finest,
                        solution.mesh.point);
    if (!corners.empty())
      halve_sizes_near_corners(solution.mesh.point, size, corners, lambda, pixel, min_size, corner_settings);
    const AdaptiveMesh::Refined refined = over_budget ? AdaptiveMesh::Refined::OverBudget
                                                      : mesh.refine_to(std::move(size), options.gradation, max_vertices);
    if (refined != AdaptiveMesh::Refined::Changed) {
      if (cycle + 1 == phase_start || start_corner_phase(cycle)) continue;  // issue 6: solve with the corner field
      // Unchanged: the sizes asked for are within sqrt(2) of the mesh, nothing to do.
      report.stop = refined == AdaptiveMesh::Refined::OverBudget ? StopReason::VertexBudget : StopReason::MinSize;
      break;
    }
    remesh_seconds = seconds_since(clock);
  }
  report.energy = report.cycles.back().energy;
  report.vertices = solution.mesh.vertex_count();
  solution.corners = std::move(corners);
  return solution;
}

}  // namespace curvesmooth
