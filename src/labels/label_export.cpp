#include <curvesmooth/contours.hpp>
#include <curvesmooth/labels.hpp>

#include "critical_radius.hpp"
#include "io/geojson_polygons.hpp"
#include "io/rounded_coordinate.hpp"
#include "io/json_enums.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace curvesmooth {

std::string label_contours_to_json(const LabelResult& result, int precision) {
  check_precision(precision);
  nlohmann::ordered_json contours = nlohmann::ordered_json::array();
  for (const LabelContour& labelled : result.contours) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const Point2& p : rounded_ring(labelled.contour.points, precision)) points.push_back({p.x, p.y});
    contours.push_back({{"points", std::move(points)},
                        {"hole", labelled.contour.hole},
                        {"parent", labelled.contour.parent},
                        {"label", labelled.label}});
  }
  const nlohmann::ordered_json document{
      {"width", result.width}, {"height", result.height}, {"contours", std::move(contours)}};
  return document.dump() + "\n";
}

std::string label_contours_to_geojson(const LabelResult& result, int precision) {
  check_precision(precision);
  // One Feature per label, a MultiPolygon of its pieces: each label's polygons as contours_to_geojson writes them (one
  // writer of rings, orientation and closure), gathered.
  nlohmann::ordered_json features = nlohmann::ordered_json::array();
  std::size_t begin = 0;
  while (begin < result.contours.size()) {
    std::size_t end = begin;
    const int label = result.contours[begin].label;
    std::vector<Contour> local;
    while (end < result.contours.size() && result.contours[end].label == label) {
      Contour contour = result.contours[end].contour;
      if (contour.parent >= 0) contour.parent -= static_cast<int>(begin);
      local.push_back(std::move(contour));
      ++end;
    }
    nlohmann::ordered_json polygons = nlohmann::ordered_json::array();
    for (auto& polygon : geojson_polygons(local, precision)) polygons.push_back(std::move(polygon.second));
    if (!polygons.empty())
      features.push_back({{"type", "Feature"},
                          {"properties", {{"label", label}}},
                          {"geometry", {{"type", "MultiPolygon"}, {"coordinates", std::move(polygons)}}}});
    begin = end;
  }
  const nlohmann::ordered_json document{{"type", "FeatureCollection"}, {"features", std::move(features)}};
  return document.dump() + "\n";
}

std::string label_stats_to_json(const LabelResult& result) {
  const double pixel = 1.0 / std::max(std::max(result.width, result.height), 1);
  nlohmann::ordered_json labels = nlohmann::ordered_json::array();
  int labels_out = 0;
  for (const LabelStats& stats : result.per_label) {
    if (stats.output_pixels > 0) ++labels_out;
    labels.push_back({{"label", stats.label},
                      {"input_pixels", stats.input_pixels},
                      {"output_pixels", stats.output_pixels},
                      {"crop", {stats.crop.x, stats.crop.y, stats.crop.width, stats.crop.height}},
                      {"energy", stats.report.energy},
                      {"vertices", stats.report.vertices},
                      {"cycles", stats.report.cycles.size()},
                      {"stop", stats.report.stop},
                      {"seconds", stats.report.seconds}});
  }
  const nlohmann::ordered_json document{{"width", result.width},
                                        {"height", result.height},
                                        {"lambda", result.lambda},
                                        {"radius_px", critical_radius_px(result.lambda, pixel)},
                                        {"seconds", result.seconds},
                                        {"background_label", result.background_label},
                                        {"background_rule", result.background_rule},
                                        {"labels_in", result.per_label.size()},
                                        {"labels_out", labels_out},
                                        {"labels", std::move(labels)}};
  return document.dump(1) + "\n";
}

}  // namespace curvesmooth
