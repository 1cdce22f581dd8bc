#include <curvesmooth/contours.hpp>

#include "io/geojson_polygons.hpp"
#include "io/rounded_coordinate.hpp"
#include "first_exception.hpp"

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
  // Each polygon on its own (on all threads when there are many), then the kept ones in the contours' order.
  std::vector<nlohmann::ordered_json> made(count);  // null where no polygon
  FirstException failure;
#pragma omp parallel for schedule(dynamic, 16) if (count > kManyPolygons)
  for (std::size_t k = 0; k < count; ++k)
    failure.run([&] {
      if (contours[k].hole || !polygon_after_rounding(contours[k].points, precision)) return;
      nlohmann::ordered_json rings = nlohmann::ordered_json::array();
      rings.push_back(linear_ring(contours[k].points, true, precision));
      for (std::size_t hole : holes[k])
        if (polygon_after_rounding(contours[hole].points, precision))
          rings.push_back(linear_ring(contours[hole].points, false, precision));
      made[k] = std::move(rings);
    });
  failure.rethrow();
  std::vector<std::pair<std::size_t, nlohmann::ordered_json>> polygons;
  for (std::size_t k = 0; k < count; ++k)
    if (!made[k].is_null()) polygons.emplace_back(k, std::move(made[k]));
  return polygons;
}

std::string feature_collection(const std::vector<std::string>& features) {
  std::size_t length = 64;
  for (const std::string& feature : features) length += feature.size() + 1;
  std::string document;
  document.reserve(length);
  document += R"({"type":"FeatureCollection","features":[)";
  bool first = true;
  for (const std::string& feature : features) {
    if (feature.empty()) continue;  // a piece with nothing to write
    if (!first) document += ',';
    document += feature;
    first = false;
  }
  document += "]}\n";
  return document;
}

std::string contours_to_geojson(const std::vector<Contour>& contours, int precision) {
  check_precision(precision);
  std::vector<std::pair<std::size_t, nlohmann::ordered_json>> polygons = geojson_polygons(contours, precision);
  std::vector<std::string> features(polygons.size());
  FirstException failure;
#pragma omp parallel for schedule(dynamic, 16) if (polygons.size() > kManyPolygons)
  for (std::size_t k = 0; k < polygons.size(); ++k)
    failure.run([&] {
      const nlohmann::ordered_json feature{
          {"type", "Feature"},
          {"properties", {{"contour", polygons[k].first}}},
          {"geometry", {{"type", "Polygon"}, {"coordinates", std::move(polygons[k].second)}}}};
      features[k] = feature.dump();
    });
  failure.rethrow();
  return feature_collection(features);
}

}  // namespace curvesmooth
