#include <curvesmooth/errors.hpp>
#include <curvesmooth/formats.hpp>
#include <curvesmooth/render.hpp>

#include "io/rounded_coordinate.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace curvesmooth {

namespace {

using Json = nlohmann::ordered_json;

/// One object's pixels: a CV_8U crop of the image (non-zero = the object's) and where the crop sits.
struct ObjectPixels {
  cv::Mat crop;
  cv::Point origin;
};

// COCO's uncompressed RLE (pycocotools' order): the image read column by column, runs alternating
// background and foreground from background. The object's pixels lie in its crop, so only the crop's
// columns are scanned; everything else is background.
Json column_major_rle(const ObjectPixels& object, int width, int height) {
  std::vector<std::int64_t> counts;
  std::int64_t position = 0;  // column-major index of the first pixel not yet counted
  const auto add_run = [&](std::int64_t start, std::int64_t end) {
    if (!counts.empty() && start == position) {
      counts.back() += end - start;  // continues the last run across a column break: no zero-length gap
    } else {
      counts.push_back(start - position);
      counts.push_back(end - start);
    }
    position = end;
  };
  const cv::Mat& crop = object.crop;
  for (int c = 0; c < crop.cols; ++c) {
    const std::int64_t column = static_cast<std::int64_t>(object.origin.x + c) * height + object.origin.y;
    for (int r = 0; r < crop.rows;) {
      if (crop.at<std::uint8_t>(r, c) == 0) {
        ++r;
        continue;
      }
      const int start = r;
      while (r < crop.rows && crop.at<std::uint8_t>(r, c) != 0) ++r;
      add_run(column + start, column + r);
    }
  }
  const std::int64_t total = static_cast<std::int64_t>(width) * height;
  if (position < total) counts.push_back(total - position);
  return Json{{"counts", counts}, {"size", {height, width}}};
}

Json flat_polygon(const Ring& ring, int precision) {
  Json coordinates = Json::array();
  for (const Point2& p : rounded_ring(ring, precision)) {
    coordinates.push_back(p.x);
    coordinates.push_back(p.y);
  }
  return coordinates;
}

/// Appends one annotation; `outer` are the polygons to use when `use_polygons`, else RLE of the pixels.
/// Returns false (and appends nothing) for an object without pixels.
bool add_annotation(Json& annotations, const ObjectPixels& object, bool use_polygons, const std::vector<const Ring*>& outer,
                    int width, int height, const CocoOptions& options, Json extra = Json::object()) {
  const int area = cv::countNonZero(object.crop);
  if (area == 0) return false;
  const cv::Rect box = cv::boundingRect(object.crop);
  Json segmentation;
  if (use_polygons) {
    segmentation = Json::array();
    for (const Ring* ring : outer) segmentation.push_back(flat_polygon(*ring, options.precision));
  } else {
    segmentation = column_major_rle(object, width, height);
  }
  Json annotation{{"id", options.first_annotation_id + static_cast<int>(annotations.size())},
                  {"image_id", options.image_id},
                  {"category_id", options.category_id},
                  {"segmentation", std::move(segmentation)},
                  {"area", area},
                  {"bbox", {object.origin.x + box.x, object.origin.y + box.y, box.width, box.height}},
                  {"iscrowd", 0}};
  for (auto& [key, value] : extra.items()) annotation[key] = value;
  annotations.push_back(std::move(annotation));
  return true;
}

Json coco_document(int width, int height, const CocoOptions& options, Json annotations) {
  return Json{{"images", {{{"id", options.image_id}, {"file_name", options.file_name}, {"width", width}, {"height", height}}}},
              {"categories", {{{"id", options.category_id}, {"name", options.category_name}, {"supercategory", ""}}}},
              {"annotations", std::move(annotations)}};
}

// The pixels of `mask` inside `outer` and outside `holes`, found in the box of the outer ring.
ObjectPixels component_pixels(const cv::Mat& mask, const Contour& outer, const std::vector<const Contour*>& holes) {
  double lo_x = mask.cols, lo_y = mask.rows, hi_x = 0.0, hi_y = 0.0;
  for (const Point2& p : outer.points) {
    lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(lo_x))), x1 = std::min(mask.cols, static_cast<int>(std::ceil(hi_x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo_y))), y1 = std::min(mask.rows, static_cast<int>(std::ceil(hi_y)));
  if (x1 <= x0 || y1 <= y0) return {cv::Mat(), {0, 0}};
  std::vector<Contour> shifted{outer};
  for (const Contour* hole : holes) shifted.push_back(*hole);
  for (Contour& ring : shifted)
    for (Point2& p : ring.points) p.x -= x0, p.y -= y0;
  cv::Mat pixels = rasterize(shifted, cv::Size(x1 - x0, y1 - y0));  // even-odd: in the outer ring, not a hole
  cv::bitwise_and(pixels, mask(cv::Rect(x0, y0, x1 - x0, y1 - y0)) != 0, pixels);
  return {pixels, {x0, y0}};
}

}  // namespace

std::string result_to_coco(const Result& result, const CocoOptions& options) {
  check_precision(options.precision);
  const cv::Mat& mask = result.mask;
  if (mask.empty() || mask.type() != CV_8UC1) throw InvalidInput("result_to_coco needs the result's CV_8UC1 mask");
  std::vector<std::vector<const Contour*>> holes(result.contours.size());
  for (const Contour& contour : result.contours)
    if (contour.hole && contour.parent >= 0 && contour.parent < static_cast<int>(result.contours.size()))
      holes[contour.parent].push_back(&contour);
  Json annotations = Json::array();
  for (std::size_t i = 0; i < result.contours.size(); ++i) {
    const Contour& outer = result.contours[i];
    if (outer.hole) continue;
    // Polygons keep the smooth sub-pixel curve; COCO's polygons cannot have holes, so those objects are RLE.
    const bool polygons = holes[i].empty() && polygon_after_rounding(outer.points, options.precision);
    add_annotation(annotations, component_pixels(mask, outer, holes[i]), polygons, {&outer.points}, mask.cols,
                   mask.rows, options);
  }
  return coco_document(mask.cols, mask.rows, options, std::move(annotations)).dump() + "\n";
}

std::string labels_to_coco(const LabelResult& result, const CocoOptions& options) {
  check_precision(options.precision);
  if (result.labels.empty() || result.labels.channels() != 1)
    throw InvalidInput("labels_to_coco needs the result's single-channel label image");
  cv::Mat labels;
  result.labels.convertTo(labels, CV_32S);
  // Each label's box, in one pass over the image.
  std::map<int, cv::Rect> boxes;
  for (int r = 0; r < labels.rows; ++r)
    for (int c = 0; c < labels.cols; ++c) {
      const int k = labels.at<std::int32_t>(r, c);
      if (k == result.background_label) continue;
      const auto [it, fresh] = boxes.try_emplace(k, c, r, 1, 1);
      if (!fresh) it->second |= cv::Rect(c, r, 1, 1);
    }
  std::map<int, std::vector<const Ring*>> outer;
  std::map<int, bool> unfit;  // a hole, or a ring too short for a polygon: RLE
  for (const LabelContour& c : result.contours) {
    if (c.contour.hole || !polygon_after_rounding(c.contour.points, options.precision)) unfit[c.label] = true;
    if (!c.contour.hole) outer[c.label].push_back(&c.contour.points);
  }
  Json annotations = Json::array();
  for (const auto& [k, box] : boxes) {
    const ObjectPixels object{labels(box) == k, box.tl()};
    const bool polygons = !unfit[k] && !outer[k].empty();
    add_annotation(annotations, object, polygons, outer[k], labels.cols, labels.rows, options, Json{{"label", k}});
  }
  return coco_document(labels.cols, labels.rows, options, std::move(annotations)).dump() + "\n";
}

}  // namespace curvesmooth
