#include <curvesmooth/contours.hpp>
#include <curvesmooth/labels.hpp>

#include "critical_radius.hpp"
#include "io/geojson_polygons.hpp"
#include "io/rounded_coordinate.hpp"
#include "io/json_enums.hpp"
#include "first_exception.hpp"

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
  // writer of rings, orientation and closure), gathered. The labels' contours come label by label; each label's
  // feature is written on its own (on all threads when there are many), then the features in the labels' order.
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // each label's contours [begin, end)
  for (std::size_t begin = 0, end = 0; begin < result.contours.size(); begin = end) {
    end = begin;
    while (end < result.contours.size() && result.contours[end].label == result.contours[begin].label) ++end;
    runs.emplace_back(begin, end);
  }
  std::vector<std::string> features(runs.size());
  FirstException failure;
#pragma omp parallel for schedule(dynamic, 16) if (runs.size() > kManyPolygons)
  for (std::size_t r = 0; r < runs.size(); ++r)
    failure.run([&] {
      const auto [begin, end] = runs[r];
      std::vector<Contour> local;
      for (std::size_t k = begin; k < end; ++k) {
        Contour contour = result.contours[k].contour;
        if (contour.parent >= 0) contour.parent -= static_cast<int>(begin);
        local.push_back(std::move(contour));
      }
      nlohmann::ordered_json polygons = nlohmann::ordered_json::array();
      for (auto& polygon : geojson_polygons(local, precision)) polygons.push_back(std::move(polygon.second));
      if (polygons.empty()) return;
      const nlohmann::ordered_json feature{{"type", "Feature"},
                                           {"properties", {{"label", result.contours[begin].label}}},
                                           {"geometry", {{"type", "MultiPolygon"}, {"coordinates", std::move(polygons)}}}};
      features[r] = feature.dump();
    });
  failure.rethrow();
  return feature_collection(features);  // (a label with no polygon left an empty piece)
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
