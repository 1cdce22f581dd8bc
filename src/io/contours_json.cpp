#include <curvesmooth/errors.hpp>
#include <curvesmooth/contours.hpp>

#include "io/rounded_coordinate.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

namespace curvesmooth {

ContourFormat contour_format_for(const std::string& path) {
  std::string lower(path);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto ends_with = [&](const std::string& suffix) {
    return lower.size() >= suffix.size() && lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".geojson")) return ContourFormat::GeoJson;
  if (ends_with(".json")) return ContourFormat::Json;
  if (ends_with(".svg")) return ContourFormat::Svg;
  throw InvalidInput(path + ": contours file must end in .svg, .json or .geojson");
}

std::string contours_to_json(const std::vector<Contour>& contours, int width, int height, int precision) {
  check_precision(precision);
  // ordered_json keeps the documented key order (width, height, contours; points, hole, parent).
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Contour& contour : contours) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const Point2& p : rounded_ring(contour.points, precision)) points.push_back({p.x, p.y});
    list.push_back({{"points", std::move(points)}, {"hole", contour.hole}, {"parent", contour.parent}});
  }
  const nlohmann::ordered_json document{{"width", width}, {"height", height}, {"contours", std::move(list)}};
  return document.dump() + "\n";
}

std::string format_contours(const std::vector<Contour>& contours, int width, int height, ContourFormat format,
                            int precision) {
  switch (format) {
    case ContourFormat::Json:
      return contours_to_json(contours, width, height, precision);
    case ContourFormat::Svg:
      return contours_to_svg(contours, width, height, precision);
    case ContourFormat::GeoJson:
      return contours_to_geojson(contours, precision);
  }
  throw InvalidInput("unknown contour format");
}

}  // namespace curvesmooth
