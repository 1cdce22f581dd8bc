#include "level_set/energy.hpp"
#include "level_set/signed_distance.hpp"
#include "level_set/transfer.hpp"
#include "level_set/zero_contour.hpp"
#include "mesh/refine.hpp"
#include "mesh/sizing.hpp"
#include "mesh/triangulation.hpp"
#include "solve/solve_cycle.hpp"
#include "synthetic/noisy_shapes.hpp"
#include "synthetic/random_mask.hpp"

#include <curvesmooth/errors.hpp>
#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace curvesmooth;

namespace {
// A band of fine sizes around a circle, graded outwards: the kind of field the loop produces.
void set_band_sizes(Delaunay& triangulation, Vec2 centre, double r, double fine, double coarse, double gradation) {
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) {
    const double d = std::abs(distance({v->point().x(), v->point().y()}, centre) - r);
    v->info().size = std::min(coarse, fine + (gradation - 1.0) * std::max(0.0, d - 3.0 * fine));
  }
}

}  // namespace

TEST_CASE("a refined mesh conforms to its sizing and keeps its quality and its rectangle", "[adaptive][mesh]") {
  const double w = 1.0, h = 0.8;
  Delaunay triangulation = uniform_triangulation(w, h, 1.0 / 16.0);
  set_band_sizes(triangulation, {0.5, 0.4}, 0.25, 0.005, 1.0 / 16.0, 1.4);
  const RefineStats stats = refine_to_sizes(triangulation, w, h);
  CHECK(stats.splits > 0);
  CHECK(stats.passes < 16);  // settled: a contraction's hole may ask for one split back, never a cycle to the cap
  CHECK(conforming_edge_fraction(triangulation) >= 0.90);  // the bar for a size-conforming mesh
  // Only edges that changed are looked at again after the first pass; none too long may be missed anywhere.
  double longest = 0.0;
  for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
    const auto a = e->first->vertex(Delaunay::cw(e->second)), b = e->first->vertex(Delaunay::ccw(e->second));
    const double length = std::hypot(a->point().x() - b->point().x(), a->point().y() - b->point().y());
    longest = std::max(longest, normalized_length(length, a->info().size, b->info().size));
  }
  CHECK(longest <= std::sqrt(2.0));
  const FlatMesh mesh = flatten(triangulation, w, h);
  CHECK(min_angle_degrees(mesh) > 20.0);  // Delaunay of well-spread points; the stated bound
  double total = 0.0;
  for (double a : mesh.area) {
    CHECK(a > 0.0);
    total += a;
  }
  CHECK(total == Approx(w * h).epsilon(1e-12));  // the hull is still exactly the rectangle
  for (int c = 0; c < 4; ++c) {
    const Vec2 corner = mesh.point[mesh.corner[c]];
    CHECK((corner.x == 0.0 || corner.x == w));
    CHECK((corner.y == 0.0 || corner.y == h));
  }
  for (const Vec2& p : mesh.point) CHECK((p.x >= 0.0 && p.x <= w && p.y >= 0.0 && p.y <= h));
}

TEST_CASE("a refinement to the sizes the mesh already meets changes nothing", "[adaptive][mesh]") {
  // The loop refines again after every solve, most vertices at the sizes of before. A vertex REFINE put back after a
  // contraction (kept) stays kept until its own size changes: re-examined at the next refinement, its short edge went,
  // the same long edge came back and the split put it back, so no refinement of the loop ever came back unchanged.
  const double w = 1.0, h = 0.8;
  Delaunay triangulation = uniform_triangulation(w, h, 1.0 / 16.0);
  set_band_sizes(triangulation, {0.5, 0.4}, 0.25, 0.005, 1.0 / 16.0, 1.4);
  const RefineStats first = refine_to_sizes(triangulation, w, h);
  int kept = 0;
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) kept += v->info().kept;
  CHECK(first.splits > 0);
  CHECK(kept > 0);  // the case this is about
  const RefineStats again = refine_to_sizes(triangulation, w, h);
  CHECK(again.splits == 0);
  CHECK(again.removals == 0);
}

TEST_CASE("P1 transfer is exact for linear fields", "[adaptive][transfer][identity]") {
  Delaunay old_triangulation = uniform_triangulation(1.0, 1.0, 0.1);
  const FlatMesh old_mesh = flatten(old_triangulation, 1.0, 1.0);
  auto linear = [](Vec2 p) { return 0.25 + 1.5 * p.x - 0.75 * p.y; };
  std::vector<double> old_values;
  for (const Vec2& p : old_mesh.point) old_values.push_back(linear(p));
  Delaunay refined = old_triangulation;
  set_band_sizes(refined, {0.5, 0.5}, 0.3, 0.01, 0.1, 1.4);
  refine_to_sizes(refined, 1.0, 1.0);
  const FlatMesh mesh = flatten(refined, 1.0, 1.0);
  const std::vector<double> values = transfer_p1(old_mesh, old_values, mesh.point);
  for (int i = 0; i < mesh.vertex_count(); ++i) CHECK(values[i] == Approx(linear(mesh.point[i])).margin(1e-12));
}

TEST_CASE("H-correction bounds the growth of sizes along every edge", "[adaptive][sizing]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.05);
  std::vector<double> size(mesh.vertex_count(), 0.05);
  size[mesh.corner[0]] = 0.001;
  const std::vector<double> asked = size;
  limit_gradation(mesh, size, 1.3);
  // The bound along every edge, both ways (boundary edges included: the small size sits at a corner); and the
  // largest such sizes: each is what was asked, or its bound from a neighbour, met exactly.
  std::vector<char> tight(mesh.vertex_count(), 0);
  for (const TriangleVertices& v : mesh.triangle)
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      const double length = distance(mesh.point[a], mesh.point[b]);
      CHECK(size[b] <= size[a] + 0.3 * length + 1e-12);
      CHECK(size[a] <= size[b] + 0.3 * length + 1e-12);
      if (std::abs(size[b] - (size[a] + 0.3 * length)) <= 1e-12) tight[b] = 1;
      if (std::abs(size[a] - (size[b] + 0.3 * length)) <= 1e-12) tight[a] = 1;
    }
  for (int i = 0; i < mesh.vertex_count(); ++i) CHECK((size[i] == asked[i] || tight[i]));
}

TEST_CASE("the adaptive loop resolves the curve at the finest size and keeps psi0 exact", "[adaptive][loop]") {
  const Vec2 centre{0.5, 0.5};
  const Polyline noisy = synthetic::radial_noise(synthetic::circle(centre, 0.3, 300), centre, 0.01, 7);
  const SignedDistance psi({noisy});
  Options options;
  options.min_size_px = 1.0;
  const double pixel = 1.0 / 128.0;
  const LevelSetSolution solution = solve_adaptive(psi, 1.0, 1.0, pixel, 20.0, options);
  REQUIRE(!solution.report.cycles.empty());
  // psi0 at every vertex of the final, refined mesh is the exact distance (never interpolated).
  for (int i = 0; i < solution.mesh.vertex_count(); ++i) CHECK(solution.psi0[i] == psi(solution.mesh.point[i]));
  // Every triangle the zero level set crosses is of the finest size class: its longest edge is
  // within sqrt(2) (the split threshold) of the minimum size, with gradation slack of one class.
  const double finest = options.min_size_px * pixel;
  int crossed = 0;
  for (const TriangleVertices& v : solution.mesh.triangle) {
    const double f0 = solution.phi[v[0]], f1 = solution.phi[v[1]], f2 = solution.phi[v[2]];
    const bool mixed = !((f0 < 0) == (f1 < 0) && (f1 < 0) == (f2 < 0));
    if (!mixed) continue;
    ++crossed;
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, distance(solution.mesh.point[v[k]], solution.mesh.point[v[(k + 1) % 3]]));
    CHECK(longest <= 2.0 * std::sqrt(2.0) * finest);
  }
  CHECK(crossed > 0);
  // Rings of the result are closed by construction; there must be exactly one (a smoothed circle).
  CHECK(zero_contour(solution.mesh, solution.phi).size() == 1);
}

// Two coarse meshes can give nearly the same energy by chance; a 1024 px mask once stopped that way at a
// 14 px mesh, with a straight wedge across the background where one triangle spanned a speck and the
// shape. The first mesh is now graded to the data before any solve, so even a tolerance so loose that any
// two cycles meet it leaves every triangle the curve crosses, and every one the data's boundary crosses,
// at the finest size.
TEST_CASE("the energy test never stops the loop on a mesh coarser than the finest size", "[adaptive][loop]") {
  const Vec2 centre{0.5, 0.5};
  const SignedDistance psi({synthetic::circle(centre, 0.3, 300), synthetic::circle({0.85, 0.2}, 0.03, 60)});
  Options options;
  options.energy_rel_tol = 0.5;
  const double pixel = 1.0 / 256.0, finest = 1.0 * pixel;  // the automatic finest size at R = 4 px
  const LevelSetSolution solution = solve_adaptive(psi, 1.0, 1.0, pixel, 2.0 / (4.0 * pixel), options);
  REQUIRE(!solution.report.cycles.empty());
  CHECK(solution.report.cycles.front().min_size <= 1.01 * finest);  // graded before the first solve
  int crossed = 0;
  for (const TriangleVertices& v : solution.mesh.triangle) {
    for (const std::vector<double>* f : {&solution.phi, &solution.psi0}) {
      const double f0 = (*f)[v[0]], f1 = (*f)[v[1]], f2 = (*f)[v[2]];
      if ((f0 < 0) == (f1 < 0) && (f1 < 0) == (f2 < 0)) continue;
      ++crossed;
      double longest = 0.0;
      for (int k = 0; k < 3; ++k)
        longest = std::max(longest, distance(solution.mesh.point[v[k]], solution.mesh.point[v[(k + 1) % 3]]));
      CHECK(longest <= 2.0 * std::sqrt(2.0) * finest);  // the split threshold, with one class of gradation slack
    }
  }
  CHECK(crossed > 0);
}

TEST_CASE("adaptive meshes reach the fine uniform energy with far fewer vertices", "[adaptive][convergence]") {
  const Vec2 centre{0.5, 0.5};
  struct Case {
    const char* name;
    Polyline curve;
    double lambda;
  };
  const Case cases[] = {
      {"noisy circle", synthetic::radial_noise(synthetic::circle(centre, 0.3, 400), centre, 0.01, 7), 20.0},
      {"noisy rectangle",
       synthetic::radial_noise(synthetic::polygon({{0.15, 0.25}, {0.85, 0.25}, {0.85, 0.75}, {0.15, 0.75}}, 100),
                               centre, 0.01, 11),
       20.0},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const SignedDistance psi({c.curve});
    Options options;
    // Adaptive vertex counts grow like 1/h and uniform ones like 1/h^2, so the ratio depends on the
    // resolution. The adaptive mesh resolves the data's boundary as well as the curve (so that no component
    // of the data is missed), which here, at a coarse 200 px, costs the noisy data's band: measured 0.2
    // (circle) and 0.26 (rectangle) of the uniform count; at 512 px the noisy circle needs 0.04
    // (bench_convergence).
    const double finest_h = 0.005;
    options.min_size_px = 1.0;
    const LevelSetSolution uniform = solve_uniform(psi, 1.0, 1.0, finest_h, c.lambda, options);
    const LevelSetSolution adaptive = solve_adaptive(psi, 1.0, 1.0, finest_h, c.lambda, options);
    const auto& cycles = adaptive.report.cycles;
    REQUIRE(!cycles.empty());
    // The problem is convex; on a finer mesh its discrete minimum can only go down to the
    // continuous one, so each refinement lowers the energy, up to the 0.5 % at which we compare.
    for (std::size_t k = 1; k < cycles.size(); ++k) CHECK(cycles[k].energy <= cycles[k - 1].energy * 1.005);
    // The curve's energy (length + lambda |S symdiff S0|, what the zero level set minimizes) must
    // match the fine uniform mesh's within 0.5 %: the band is as fine as the uniform mesh there.
    const double uniform_curve = curve_energy(uniform.mesh, uniform.phi, uniform.psi0,
                                              std::vector<double>(uniform.mesh.vertex_count(), c.lambda)).total();
    const double adaptive_curve = curve_energy(adaptive.mesh, adaptive.phi, adaptive.psi0,
                                               std::vector<double>(adaptive.mesh.vertex_count(), c.lambda)).total();
    INFO("curve energy adaptive " << adaptive_curve << " uniform " << uniform_curve);
    CHECK(adaptive_curve <= uniform_curve * 1.005);
    // The paper's E also integrates |phi - psi0| far from the curve, where the minimizer rounds the
    // corners of psi0's inner level sets (along the medial axis); the adaptive mesh is coarse there by
    // design, so E may sit a little above the uniform value: bounded here at 1 %.
    INFO("paper energy adaptive " << adaptive.report.energy << " uniform " << uniform.report.energy);
    CHECK(adaptive.report.energy <= uniform.report.energy * 1.01);
    CHECK(adaptive.report.vertices <= uniform.report.vertices / 3);
  }
}

TEST_CASE("topology changes: near disks merge, a small blob vanishes, a pinhole closes", "[adaptive][topology]") {
  const int size = 128;
  Options options;
  options.radius_px = 8.0;  // blobs thinner than about 8 px vanish (lambda = 2 / (R p))
  SECTION("two disks closer than the smoothing scale merge") {
    cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
    cv::circle(mask, {44, 64}, 20, cv::Scalar(255), cv::FILLED);
    cv::circle(mask, {84, 64}, 20, cv::Scalar(255), cv::FILLED);  // 40 px apart: they overlap into a waist
    // A 4-px gap, 28 px tall: filling it costs lambda * area = (2/8) * 4 * 28 = 28 px of energy and
    // saves the gap's two walls, 56 px of length, so the minimizer bridges it (Chan-Esedoglu).
    cv::rectangle(mask, cv::Rect(62, 50, 4, 28), cv::Scalar(0), cv::FILLED);
    const Result result = smooth(mask, options);
    int outer = 0;
    for (const Contour& c : result.contours) outer += c.hole ? 0 : 1;
    CHECK(outer == 1);
  }
  SECTION("a blob below the scale vanishes while a large one stays") {
    cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
    cv::circle(mask, {40, 64}, 25, cv::Scalar(255), cv::FILLED);
    cv::circle(mask, {100, 64}, 4, cv::Scalar(255), cv::FILLED);  // radius 4 < 8: removed
    const Result result = smooth(mask, options);
    CHECK(result.contours.size() == 1);
    CHECK(result.mask.at<unsigned char>(64, 100) == 0);
    CHECK(result.mask.at<unsigned char>(64, 40) == 255);
  }
  SECTION("a pinhole closes") {
    cv::Mat mask(size, size, CV_8UC1, cv::Scalar(0));
    cv::circle(mask, {64, 64}, 40, cv::Scalar(255), cv::FILLED);
    cv::circle(mask, {64, 64}, 2, cv::Scalar(0), cv::FILLED);
    const Result result = smooth(mask, options);
    CHECK(result.contours.size() == 1);
    CHECK(result.mask.at<unsigned char>(64, 64) == 255);
  }
}

TEST_CASE("the vertex budget bounds the mesh on a noise mask and the stop says so", "[adaptive][budget]") {
  // Random pixels: boundary everywhere, so the data band asks for the finest size over the whole image. The
  // estimate integrates the density 2 / (sqrt(3) size^2) of an equilateral mesh; refinement accepts edges
  // down to 1/sqrt(2) of their size, up to twice that density: the bound checked.
  const cv::Mat noise = synthetic::random_mask(200, 200, 5);
  Options options;
  options.model = Model::Paper;
  options.max_vertices = 20000;
  const Result result = smooth(noise, options);
  CHECK(result.report.stop == StopReason::VertexBudget);
  CHECK(result.report.vertices <= 2 * options.max_vertices);
  CHECK(result.report.vertices > options.max_vertices / 10);
  options.max_vertices = 0;  // automatic: on noise the image term (one per pixel plus 100000) is the smaller
  const Result automatic = smooth(noise, options);
  CHECK(automatic.report.vertex_budget == 200 * 200 + 100000);
  CHECK(automatic.report.vertices <= 2 * automatic.report.vertex_budget);
}

TEST_CASE("the automatic vertex budget follows the boundary, not the image, and does not bind on a real shape",
          "[adaptive][budget]") {
  // One disk of radius 100 px on a 2048^2 image: 628 px of boundary, 4.2 million pixels.
  const int n = 2048;
  cv::Mat disk(n, n, CV_8UC1, cv::Scalar(0));
  cv::circle(disk, {900, 700}, 100, cv::Scalar(255), cv::FILLED);
  Options options;
  options.radius_px = 4.0;  // the finest size is the automatic 1 px here (a clean disk reads R 2 px)
  const Result result = smooth(disk, options);
  // The data's boundary is the pixel staircase: 4 / pi times the circle's length, 800 px; the finest size 1 px.
  const double boundary_over_min_size = 4.0 / std::acos(-1.0) * 2.0 * std::acos(-1.0) * 100.0 / 1.0;
  // 48 vertices per min_size of boundary plus 100000 (options.hpp): far below one per pixel.
  CHECK(result.report.vertex_budget < 100000 + 50 * boundary_over_min_size);
  CHECK(result.report.vertex_budget < n * n / 10);
  CHECK(result.report.stop != StopReason::VertexBudget);
  CHECK(result.report.vertices < result.report.vertex_budget);
}

TEST_CASE("validate refuses a finest mesh size below 0.1 px, as the command line does", "[adaptive][options]") {
  Options options;
  CHECK(options.min_size_px == 0.0);  // automatic
  CHECK_NOTHROW(validate(options));
  options.min_size_px = 0.1;
  CHECK_NOTHROW(validate(options));
  for (const double bad : {0.099, 1e-300, -0.0 - 1.0, std::nan("")}) {
    options.min_size_px = bad;
    CHECK_THROWS_AS(validate(options), InvalidInput);
  }
}

TEST_CASE("the finest size is half the radius under the polish, a quarter where the curve is the output or lambda is "
          "raised", "[adaptive][loop]") {
  // R = 2 px on a 256 px image: R / 2 = 1 px (also min_size_px), R / 4 = 0.5 px. The cycle's min_size is the smallest
  // mean edge length at a vertex, within [1 / sqrt(2), sqrt(2)] of the finest size.
  const Vec2 centre{0.5, 0.5};
  const SignedDistance psi({synthetic::circle(centre, 0.3, 300)});
  const double pixel = 1.0 / 256.0, lambda = 2.0 / (2.0 * pixel);
  const auto finest_edge_px = [&](const Options& options, const PixelMap& floor) {
    const LevelSetSolution solution = solve_adaptive(psi, 1.0, 1.0, pixel, lambda, options, floor);
    REQUIRE(!solution.report.cycles.empty());
    return solution.report.cycles.front().min_size / pixel;
  };
  Options polished;
  CHECK(finest_edge_px(polished, PixelMap()) >= 1.0 / std::sqrt(2.0));
  Options paper;
  paper.model = Model::Paper;
  CHECK(finest_edge_px(paper, PixelMap()) <= 0.5 * std::sqrt(2.0));
  PixelMap floor;  // a thin part's floor somewhere in the image
  floor.pixel = pixel;
  floor.image = cv::Size(256, 256);
  floor.origin = cv::Point(10, 10);
  floor.value = cv::Mat(4, 4, CV_32FC1, cv::Scalar(static_cast<float>(4.0 * lambda)));
  CHECK(finest_edge_px(polished, floor) <= 0.5 * std::sqrt(2.0));
}

TEST_CASE("the automatic finest size is 1 px up to R = 8 px and R / 8 above it under the polish; an asked size is kept",
          "[adaptive][loop]") {
  // A circle of radius 0.3 on a 256 px image; the cycle's min_size (the smallest mean edge length at a vertex) is
  // within [1 / sqrt(2), sqrt(2)] of the finest size.
  const SignedDistance psi({synthetic::circle({0.5, 0.5}, 0.3, 300)});
  const double pixel = 1.0 / 256.0;
  const auto finest_edge_px = [&](double radius_px, const Options& options) {
    const LevelSetSolution solution = solve_adaptive(psi, 1.0, 1.0, pixel, 2.0 / (radius_px * pixel), options, PixelMap());
    REQUIRE(!solution.report.cycles.empty());
    return solution.report.cycles.front().min_size / pixel;
  };
  const auto within = [](double edge, double size) { return edge >= size / std::sqrt(2.0) && edge <= size * std::sqrt(2.0); };
  const Options automatic;
  CHECK(within(finest_edge_px(4.0, automatic), 1.0));
  CHECK(within(finest_edge_px(8.0, automatic), 1.0));
  CHECK(within(finest_edge_px(16.0, automatic), 2.0));
  CHECK(within(finest_edge_px(32.0, automatic), 4.0));
  Options asked;  // asked for, a size is the finest size at any radius
  asked.min_size_px = 1.0;
  CHECK(within(finest_edge_px(16.0, asked), 1.0));
  Options paper;  // the curve is the output: R / 4, capped at 1 px
  paper.model = Model::Paper;
  CHECK(within(finest_edge_px(16.0, paper), 1.0));
}

TEST_CASE("the finer finest size follows the rings lambda is raised on, the coarser one the rest", "[adaptive][loop]") {
  // R = 3 px on a 256 px image: R / 4 = 0.75 px on the raised ring, R / 2 = 1.5 px capped by min_size_px (1 px)
  // elsewhere; 0.75 and 1 are no power of two apart, and the raised ring is short: the lattice (0.5, 1).
  const double pixel = 1.0 / 256.0, lambda = 2.0 / (3.0 * pixel);
  const Vec2 small_centre{0.1, 0.1};
  const std::vector<Polyline> rings{synthetic::circle({0.5, 0.5}, 0.3, 600), synthetic::circle(small_centre, 0.02, 200)};
  const SignedDistance psi(rings);
  PixelMap floor;  // a thin part's floor over pixels 20..31, around the small circle only
  floor.pixel = pixel;
  floor.image = cv::Size(256, 256);
  floor.origin = cv::Point(20, 20);
  floor.value = cv::Mat(12, 12, CV_32FC1, cv::Scalar(static_cast<float>(4.0 * lambda)));
  const LevelSetSolution solution =
      solve_adaptive(psi, 1.0, 1.0, pixel, lambda, Options{}, floor, {}, {}, raised_rings(rings, floor, lambda));
  const std::vector<double> edge = mean_edge_length(solution.mesh);
  double small_coarsest = 0.0, large_finest = 1.0;
  int small_count = 0, large_count = 0;
  for (int i = 0; i < solution.mesh.vertex_count(); ++i) {
    if (std::abs(solution.psi0[i]) >= pixel) continue;  // well inside the band, 2 sizes wide
    if (distance(solution.mesh.point[i], small_centre) < 0.05)
      small_coarsest = std::max(small_coarsest, edge[i] / pixel), ++small_count;
    else
      large_finest = std::min(large_finest, edge[i] / pixel), ++large_count;
  }
  REQUIRE(small_count > 100);
  REQUIRE(large_count > 1000);
  // A vertex's mean edge length is within sqrt(2) of its level's size: at most 0.71 px on the raised ring. The large
  // ring's are all at the 1 px level (0.999 px here); at 0.75 px, the rule before, the same lattice reads 0.75.
  CHECK(small_coarsest <= 0.5 * std::sqrt(2.0));
  CHECK(large_finest >= 0.9);
}
