// The active part of the primal-dual solver (src/level_set/active_part.hpp): the classes of the local gaps, the
// class below which elements rest, the part's selection and its copies.
#include "level_set/active_part.hpp"
#include "mesh/triangulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

using namespace curvesmooth;

namespace {

// The whole mesh's CSR of (triangle, corner) pairs per vertex, as 4 t + k in triangle order (as the solver's).
std::pair<std::vector<int>, std::vector<int>> corners_of(const FlatMesh& mesh) {
  std::vector<int> first(mesh.vertex_count() + 1, 0);
  for (const TriangleVertices& v : mesh.triangle)
    for (const int i : v) ++first[i + 1];
  for (int i = 0; i < mesh.vertex_count(); ++i) first[i + 1] += first[i];
  std::vector<int> corner(first.back()), next(first.begin(), first.end() - 1);
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) corner[next[mesh.triangle[t][k]]++] = 4 * t + k;
  return {first, corner};
}

}  // namespace

TEST_CASE("a gap class bounds its terms and the class below it bounds none of them", "[active][identity]") {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> exponent(-70.0, 2.0);
  for (int k = 0; k < 20000; ++k) {
    const double term = std::exp2(exponent(random));
    const int c = gap_class(term);
    CHECK(term <= class_bound(c));
    if (term >= 0x1p-63) {
      REQUIRE(c >= 1);
      CHECK(class_bound(c - 1) <= term);  // the classes are the quarters of each octave, in order
    } else {
      CHECK(c == 0);
    }
  }
  CHECK(gap_class(0.0) == 0);
  CHECK(gap_class(-1e-12) == 0);  // a rounding below 0
  CHECK(gap_class(std::nan("")) == 0);
  CHECK(gap_class(0x1p-63) == 1);
  CHECK(class_bound(1) == 1.25 * 0x1p-63);
  CHECK(gap_class(1.5) == kGapClasses - 1);
}

TEST_CASE("the hot class leaves at most the budget in the classes below it", "[active][identity]") {
  ClassCounts counts{};
  counts[0] = 1000;  // at most 1000 * 2^-63
  counts[100] = 50;
  counts[180] = 3;
  const double below_100 = 1000 * class_bound(0), below_180 = below_100 + 50 * class_bound(100);
  CHECK(hot_class(counts, 0.5 * below_100) == 0);  // nothing may rest
  CHECK(hot_class(counts, below_100) == 100);
  CHECK(hot_class(counts, 0.5 * (below_100 + below_180)) == 100);
  CHECK(hot_class(counts, below_180) == 180);
  CHECK(hot_class(counts, 1e300) == kGapClasses);  // every element may rest
  CHECK(hot_class(counts, -1.0) == 0);
  ClassCounts only_high{};
  only_high[100] = 1;
  CHECK(hot_class(only_high, -1.0) == 0);  // a budget below 0 lets nothing rest, empty classes included
  CHECK(hot_class(only_high, 0.0) == 100);
  CHECK(hot_class(ClassCounts{}, 0.0) == kGapClasses);
}

TEST_CASE("the active part holds its seeds' ring and every triangle at a stepped vertex, summed in the whole "
          "mesh's order",
          "[active]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.05);
  const auto [first, corner] = corners_of(mesh);
  std::vector<std::uint8_t> vertex_class(mesh.vertex_count(), 0), triangle_class(mesh.triangle_count(), 0);
  const int seed = mesh.vertex_count() / 2, hot_triangle = mesh.triangle_count() / 5;
  vertex_class[seed] = 200;
  triangle_class[hot_triangle] = 120;
  ActivePart part(mesh.vertex_count());
  part.select(mesh, triangle_class, vertex_class, 100);

  // The seeds: the hot vertex and the hot triangle's corners; stepped: they and every vertex of a triangle at one.
  std::vector<int> seeds{seed, mesh.triangle[hot_triangle][0], mesh.triangle[hot_triangle][1],
                         mesh.triangle[hot_triangle][2]};
  std::vector<int> expected;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    if (std::any_of(v.begin(), v.end(), [&](int i) { return std::count(seeds.begin(), seeds.end(), i) > 0; }))
      expected.insert(expected.end(), v.begin(), v.end());
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  const std::vector<int> stepped(part.vertices().begin(), part.vertices().begin() + part.stepped_count());
  CHECK(stepped == expected);
  for (int i = 0; i < mesh.vertex_count(); ++i)
    CHECK(part.steps(i) == std::binary_search(expected.begin(), expected.end(), i));
  // Its triangles: every triangle with a stepped corner, and no other, in the mesh's order.
  std::vector<int> expected_triangles;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleVertices& v = mesh.triangle[t];
    if (std::any_of(v.begin(), v.end(), [&](int i) { return std::binary_search(expected.begin(), expected.end(), i); }))
      expected_triangles.push_back(t);
  }
  CHECK(part.triangles() == expected_triangles);

  // Each stepped vertex's pairs, read back to the whole mesh's numbers, are its pairs there, in the same order.
  std::vector<double> phi(mesh.vertex_count()), xi(mesh.vertex_count()), phi_bar(mesh.vertex_count()),
      psi0(mesh.vertex_count()), tau(mesh.vertex_count()), shrink(mesh.vertex_count());
  std::vector<TriangleDual> record(mesh.triangle_count());
  std::vector<double> dual_step(mesh.triangle_count());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    phi[i] = value(random);
    xi[i] = value(random);
    phi_bar[i] = value(random);
    psi0[i] = value(random);
    tau[i] = value(random);
    shrink[i] = value(random);
  }
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    record[t].y = {value(random), value(random)};
    dual_step[t] = value(random);
  }
  const StepArrays whole{mesh.triangle.data(), record.data(), dual_step.data(), first.data(), corner.data(),
                         phi.data(), xi.data(), phi_bar.data(), psi0.data(), tau.data(), shrink.data()};
  part.copy_in(whole);
  const StepArrays& a = part.arrays();
  for (int k = 0; k < part.stepped_count(); ++k) {
    const int v = part.vertices()[k];
    std::vector<int> pairs;
    for (int e = a.first[k]; e < a.first[k + 1]; ++e)
      pairs.push_back(4 * part.triangles()[a.corner[e] >> 2] + (a.corner[e] & 3));
    CHECK(pairs == std::vector<int>(corner.begin() + first[v], corner.begin() + first[v + 1]));
    CHECK(a.phi[k] == phi[v]);
    CHECK(a.psi0[k] == psi0[v]);
    CHECK(a.tau[k] == tau[v]);
  }
  for (std::size_t k = 0; k < part.triangles().size(); ++k) {
    const int t = part.triangles()[k];
    for (int c = 0; c < 3; ++c) CHECK(part.vertices()[a.triangle[k][c]] == mesh.triangle[t][c]);
    CHECK(a.record[k].y.x == record[t].y.x);
    CHECK(a.dual_step[k] == dual_step[t]);
  }
  // The resting vertices of the part's triangles are read at phi_bar = xi.
  for (std::size_t k = part.stepped_count(); k < part.vertices().size(); ++k) {
    CHECK_FALSE(part.steps(part.vertices()[k]));
    CHECK(a.phi_bar[k] == xi[part.vertices()[k]]);
  }

  // Copied back, the part's duals and stepped vertices land where they came from; nothing else changes.
  const std::vector<double> phi_before = phi, xi_before = xi, phi_bar_before = phi_bar;
  for (int k = 0; k < part.stepped_count(); ++k) a.phi[k] += 1.0, a.xi[k] += 2.0, a.phi_bar[k] += 3.0;
  for (std::size_t k = 0; k < part.triangles().size(); ++k) a.record[k].y.x += 4.0;
  part.copy_back(whole);
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const double moved = part.steps(i) ? 1.0 : 0.0;
    CHECK(phi[i] == phi_before[i] + moved);
    CHECK(xi[i] == xi_before[i] + 2.0 * moved);
    CHECK(phi_bar[i] == phi_bar_before[i] + 3.0 * moved);
  }
}

TEST_CASE("an active part selected again forgets the last one", "[active]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.1);
  const auto [first, corner] = corners_of(mesh);
  std::vector<std::uint8_t> vertex_class(mesh.vertex_count(), 0), triangle_class(mesh.triangle_count(), 0);
  ActivePart part(mesh.vertex_count());
  vertex_class[3] = 50;
  part.select(mesh, triangle_class, vertex_class, 10);
  REQUIRE(part.steps(3));
  vertex_class[3] = 0;
  part.select(mesh, triangle_class, vertex_class, 10);
  CHECK(part.stepped_count() == 0);
  CHECK(part.triangle_count() == 0);
  for (int i = 0; i < mesh.vertex_count(); ++i) CHECK_FALSE(part.steps(i));
  // A hot triangle's seeds too.
  triangle_class[5] = 50;
  part.select(mesh, triangle_class, vertex_class, 10);
  REQUIRE(part.steps(mesh.triangle[5][0]));
  triangle_class[5] = 0;
  part.select(mesh, triangle_class, vertex_class, 10);
  CHECK(part.stepped_count() == 0);
  CHECK(part.triangle_count() == 0);
}

TEST_CASE("the active part chosen by a team of threads is the one chosen by one", "[active]") {
  const FlatMesh mesh = uniform_flat_mesh(1.0, 1.0, 0.004);
  std::vector<std::uint8_t> vertex_class(mesh.vertex_count(), 0), triangle_class(mesh.triangle_count(), 0);
  std::mt19937 random(9);
  std::uniform_int_distribution<int> level(0, 120);
  for (auto& c : vertex_class) c = static_cast<std::uint8_t>(level(random) > 118 ? 150 : 3);
  for (auto& c : triangle_class) c = static_cast<std::uint8_t>(level(random) > 119 ? 140 : 5);
  ActivePart one(mesh.vertex_count());
  one.select(mesh, triangle_class, vertex_class, 100);
  REQUIRE(one.triangle_count() > 0);
  REQUIRE(one.triangle_count() < mesh.triangle_count() / 2);
  for (int threads : {2, 3}) {
    ActivePart team(mesh.vertex_count());
    // Twice, so that the second choice starts from the first one's marks, as the solver's does.
    std::vector<std::uint8_t> other(triangle_class.size(), 0);
#pragma omp parallel num_threads(threads)
    {
      team.select(mesh, other, vertex_class, 100);
      team.select(mesh, triangle_class, vertex_class, 100);
    }
    CHECK(team.vertices() == one.vertices());
    CHECK(team.triangles() == one.triangles());
    CHECK(team.stepped_count() == one.stepped_count());
    for (int v = 0; v < mesh.vertex_count(); v += 97) CHECK(team.steps(v) == one.steps(v));
    // The arrays the steps read: each stepped vertex's pairs in the same order, the triangles in the same numbers.
    const StepArrays &a = team.arrays(), &b = one.arrays();
    const int stepped = one.stepped_count();
    CHECK(std::equal(a.first, a.first + stepped + 1, b.first));
    CHECK(std::equal(a.corner, a.corner + b.first[stepped], b.corner));
    CHECK(std::equal(a.triangle, a.triangle + one.triangle_count(), b.triangle));
  }
}
