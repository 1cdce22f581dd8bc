#include <curvesmooth/formats.hpp>

#include "io/rounded_coordinate.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace curvesmooth {

namespace {

using Json = nlohmann::ordered_json;

// labelme 5's layout; it warns only when the major version differs from its own.
constexpr const char* kLabelmeVersion = "5.2.1";

Json shape(const Ring& ring, const std::string& label, int group, bool hole, int precision) {
  Json points = Json::array();
  for (const Point2& p : rounded_ring(ring, precision)) points.push_back({p.x, p.y});
  return Json{{"label", label},           {"points", std::move(points)}, {"group_id", group},
              {"description", ""},        {"shape_type", "polygon"},     {"flags", {{"hole", hole}}}};
}

Json labelme_document(Json shapes, int width, int height, const LabelmeOptions& options) {
  return Json{{"version", kLabelmeVersion}, {"flags", Json::object()},   {"shapes", std::move(shapes)},
              {"imagePath", options.image_path}, {"imageData", nullptr}, {"imageHeight", height},
              {"imageWidth", width}};
}

}  // namespace

std::string result_to_labelme(const Result& result, const LabelmeOptions& options) {
  check_precision(options.precision);
  // Components are numbered as the outer rings come, from 1; a hole joins its outer ring's group.
  std::vector<int> group(result.contours.size(), 0);
  int components = 0;
  for (std::size_t i = 0; i < result.contours.size(); ++i)
    if (!result.contours[i].hole) group[i] = ++components;
  Json shapes = Json::array();
  for (std::size_t i = 0; i < result.contours.size(); ++i) {
    const Contour& c = result.contours[i];
    if (!polygon_after_rounding(c.points, options.precision)) continue;
    const bool parent_ok = c.parent >= 0 && c.parent < static_cast<int>(result.contours.size());
    const int g = c.hole ? (parent_ok ? group[c.parent] : 0) : group[i];
    shapes.push_back(shape(c.points, options.label, g, c.hole, options.precision));
  }
  return labelme_document(std::move(shapes), result.mask.cols, result.mask.rows, options).dump() + "\n";
}

std::string labels_to_labelme(const LabelResult& result, const LabelmeOptions& options) {
  check_precision(options.precision);
  Json shapes = Json::array();
  for (const LabelContour& c : result.contours) {
    if (!polygon_after_rounding(c.contour.points, options.precision)) continue;
    shapes.push_back(shape(c.contour.points, std::to_string(c.label), c.label, c.contour.hole, options.precision));
  }
  return labelme_document(std::move(shapes), result.width, result.height, options).dump() + "\n";
}

}  // namespace curvesmooth
