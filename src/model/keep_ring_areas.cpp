#include "model/keep_ring_areas.hpp"

#include "model/model_settings.hpp"
#include "model/polish.hpp"
#include "geometry/point_grid.hpp"
#include "geometry/rings.hpp"
#include "level_set/flow.hpp"
#include "level_set/zero_contour.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace curvesmooth {

namespace {

// Every vertex of every ring, with the index of its ring.
struct RingPoints {
  std::vector<Vec2> point;
  std::vector<int> ring;
};

RingPoints ring_points(const std::vector<Polyline>& rings) {
  RingPoints all;
  for (int r = 0; r < static_cast<int>(rings.size()); ++r)
    for (const Vec2& p : rings[r]) all.point.push_back(p), all.ring.push_back(r);
  return all;
}

// Integral of the weight along a ring (the weight of a segment: the mean of its ends'), without the
// pieces along the image's sides.
double free_weighted_length(const Polyline& ring, const double* weight, double width, double height) {
  const double tolerance = model_settings().ring_areas.side_tolerance * std::max(width, height);
  auto on_same_side = [&](Vec2 a, Vec2 b) {
    auto near = [&](double v, double side) { return std::abs(v - side) <= tolerance; };
    return (near(a.x, 0.0) && near(b.x, 0.0)) || (near(a.x, width) && near(b.x, width)) ||
           (near(a.y, 0.0) && near(b.y, 0.0)) || (near(a.y, height) && near(b.y, height));
  };
  double length = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const std::size_t next = (i + 1) % ring.size();
    if (!on_same_side(ring[i], ring[next])) length += 0.5 * (weight[i] + weight[next]) * distance(ring[i], ring[next]);
  }
  return length;
}

// The ring of `before` that most of `ring`'s points (up to match_samples of them, evenly spaced) lie nearest to,
// within the grid's reach; -1 when fewer than match_share of them find one.
int matching_ring(const Polyline& ring, const PointGrid& before_grid, const RingPoints& before) {
  const RingAreaSettings& settings = model_settings().ring_areas;
  const int samples = std::min<int>(settings.match_samples, static_cast<int>(ring.size()));
  std::map<int, int> votes;
  for (int s = 0; s < samples; ++s) {
    const int nearest = before_grid.nearest(ring[s * ring.size() / samples]);
    if (nearest >= 0) ++votes[before.ring[nearest]];
  }
  int best = -1, best_votes = 0;
  for (const auto& [candidate, count] : votes)
    if (count > best_votes) best = candidate, best_votes = count;
  return best_votes >= settings.match_share * samples ? best : -1;
}

}  // namespace

int keep_ring_areas(const FlatMesh& mesh, std::vector<double>& phi, const std::vector<Polyline>& before,
                    double width, double height, double band, double max_offset, const std::vector<Vec2>& held,
                    double held_radius) {
  const std::vector<Polyline> after = zero_contour(mesh, phi);
  if (after.empty() || before.empty() || !(band > 0.0)) return 0;
  const RingPoints before_points = ring_points(before), after_points = ring_points(after);
  const PointGrid before_grid(before_points.point, band), after_grid(after_points.point, band);
  // Matches both ways: a ring after the polish with several rings before it (a merge), or one before
  // with several after it (a split), has no area to go back to.
  std::vector<int> match(after.size()), sources(after.size(), 0), claims(before.size(), 0);
  for (std::size_t j = 0; j < after.size(); ++j)
    if ((match[j] = matching_ring(after[j], before_grid, before_points)) >= 0) ++claims[match[j]];
  for (const Polyline& ring : before) {
    const int j = matching_ring(ring, after_grid, after_points);
    if (j >= 0) ++sources[j];
  }
  const std::vector<double> point_weight = distance_guard(after_points.point, held, held_radius);
  std::vector<double> delta(after.size(), 0.0);
  int moved = 0;
  for (std::size_t j = 0, first = 0; j < after.size(); first += after[j].size(), ++j) {
    if (match[j] < 0 || claims[match[j]] != 1 || sources[j] > 1) continue;
    const double area_before = twice_signed_area(before[match[j]]), area_after = twice_signed_area(after[j]);
    if ((area_before > 0.0) != (area_after > 0.0)) continue;  // a hole matched to an outer ring, or back
    const double length = free_weighted_length(after[j], &point_weight[first], width, height);
    if (!(length > 0.0)) continue;
    delta[j] = std::clamp(0.5 * (area_before - area_after) / length, -max_offset, max_offset);
    moved += delta[j] != 0.0;
  }
  if (moved == 0) return 0;

  // phi -> signed distance, less w delta of the nearest ring within the band (phi < 0 inside, so the
  // curve moves outwards by w delta). Beyond the band |phi| > band > delta: no new zero crossing there.
  const std::vector<double> d = distance_to_zero_set(mesh, phi);
  const std::vector<double> vertex_weight = distance_guard(mesh.point, held, held_radius);
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    const double signed_d = signed_distance_at(phi[i], d[i]);
    double shift = 0.0;
    if (std::abs(signed_d) < band) {
      const int nearest = after_grid.nearest(mesh.point[i]);
      if (nearest >= 0) shift = vertex_weight[i] * delta[after_points.ring[nearest]];
    }
    phi[i] = signed_d - shift;
  }
  return moved;
}

}  // namespace curvesmooth
