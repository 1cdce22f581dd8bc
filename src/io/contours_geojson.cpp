#include <curvesmooth/contours.hpp>

#include "io/geojson_polygons.hpp"
#include "io/rounded_coordinate.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace curvesmooth {

namespace {

// A closed GeoJSON linear ring with the wanted orientation (shoelace sign as written).
// The orientation is the unrounded ring's, so rounding never flips it.
nlohmann::ordered_json linear_ring(const Ring& ring, bool counter_clockwise, int precision) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const bool reverse = (signed_area(ring) > 0.0) != counter_clockwise;
  const Ring rounded = rounded_ring(ring, precision);
  const std::size_t n = rounded.size();
  for (std::size_t k = 0; k <= n; ++k) {
    const Point2& p = rounded[reverse ? (n - k % n) % n : k % n];
    out.push_back({p.x, p.y});
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::size_t, nlohmann::ordered_json>> geojson_polygons(const std::vector<Contour>& contours,
                                                                             int precision) {
  const std::size_t count = contours.size();
  std::vector<std::vector<std::size_t>> holes(count);
  for (std::size_t k = 0; k < count; ++k) {
    const int parent = contours[k].parent;
    if (contours[k].hole && parent >= 0 && parent < static_cast<int>(count) && !contours[parent].hole)
      holes[parent].push_back(k);
  }
  std::vector<std::pair<std::size_t, nlohmann::ordered_json>> polygons;
  for (std::size_t k = 0; k < count; ++k) {
    if (contours[k].hole || !polygon_after_rounding(contours[k].points, precision)) continue;
    nlohmann::ordered_json rings = nlohmann::ordered_json::array();
    rings.push_back(linear_ring(contours[k].points, true, precision));
    for (std::size_t hole : holes[k])
      if (polygon_after_rounding(contours[hole].points, precision)) rings.push_back(linear_ring(contours[hole].points, false, precision));
    polygons.emplace_back(k, std::move(rings));
  }
  return polygons;
}

std::string contours_to_geojson(const std::vector<Contour>& contours, int precision) {
  check_precision(precision);
  nlohmann::ordered_json features = nlohmann::ordered_json::array();
  for (auto& [k, rings] : geojson_polygons(contours, precision))
    features.push_back({{"type", "Feature"},
                        {"properties", {{"contour", k}}},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", std::move(rings)}}}});
  const nlohmann::ordered_json document{{"type", "FeatureCollection"}, {"features", std::move(features)}};
  return document.dump() + "\n";
}

}  // namespace curvesmooth
