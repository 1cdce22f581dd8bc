// COCO and labelme writers (formats.hpp): what a consumer rebuilds from the file is the mask's objects.
#include <curvesmooth/curvesmooth.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

using namespace curvesmooth;
using nlohmann::json;

namespace {

// COCO's uncompressed RLE decoded as pycocotools does: column-major runs, background first.
cv::Mat decode_rle(const json& rle) {
  const int height = rle.at("size").at(0), width = rle.at("size").at(1);
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  std::int64_t position = 0;
  bool foreground = false;
  for (const json& count : rle.at("counts")) {
    const std::int64_t n = count.get<std::int64_t>();
    REQUIRE(n >= 0);
    for (std::int64_t i = position; i < position + n && foreground; ++i)
      mask.at<std::uint8_t>(static_cast<int>(i % height), static_cast<int>(i / height)) = 255;
    position += n;
    foreground = !foreground;
  }
  CHECK(position == static_cast<std::int64_t>(width) * height);  // the counts cover the image exactly
  return mask;
}

// COCO polygons [[x1, y1, ...], ...] back to rings.
std::vector<Contour> polygon_rings(const json& polygons) {
  std::vector<Contour> rings;
  for (const json& flat : polygons) {
    REQUIRE(flat.size() % 2 == 0);
    Contour ring;
    for (std::size_t i = 0; i < flat.size(); i += 2) ring.points.push_back({flat[i].get<double>(), flat[i + 1].get<double>()});
    rings.push_back(ring);
  }
  return rings;
}

// An annotation's pixels, as a COCO reader rebuilds them (polygons: pixel centres inside, even-odd).
cv::Mat annotation_pixels(const json& annotation, cv::Size size) {
  const json& segmentation = annotation.at("segmentation");
  if (segmentation.is_object()) return decode_rle(segmentation);
  return rasterize(polygon_rings(segmentation), size);
}

// A mask with every kind of object: a ring with a hole and an island in it, a plain blob, a band that
// runs from the top edge to the bottom edge (RLE runs joining across columns), a one-pixel object.
cv::Mat test_mask() {
  cv::Mat mask(60, 80, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {25, 28}, 20, cv::Scalar(255), cv::FILLED);
  cv::circle(mask, {25, 28}, 10, cv::Scalar(0), cv::FILLED);
  cv::circle(mask, {25, 28}, 3, cv::Scalar(255), cv::FILLED);
  cv::ellipse(mask, {60, 15}, {8, 5}, 30, 0, 360, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(70, 0, 4, 60)).setTo(255);
  mask.at<std::uint8_t>(50, 55) = 255;
  return mask;
}

// A Result whose contours are the mask's exact pixel-edge rings (rasterize gives the mask back).
Result exact_result(const cv::Mat& mask) {
  Result result;
  result.mask = mask.clone();
  result.contours = mask_contours(mask);
  return result;
}

// The mask's objects as a COCO reader should find them: its 4-connected components (mask_contours keeps
// diagonal neighbours apart), each as a mask.
std::vector<cv::Mat> components(const cv::Mat& mask) {
  cv::Mat ids;
  const int n = cv::connectedComponents(mask, ids, 4, CV_32S);
  std::vector<cv::Mat> out;
  for (int k = 1; k < n; ++k) out.push_back(ids == k);
  return out;
}

bool same_pixels(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero((a != 0) != (b != 0)) == 0; }

// Every annotation's own checks: its pixels are non-empty, match area and bbox, its polygons are valid.
std::vector<cv::Mat> check_annotations(const json& coco, cv::Size size) {
  std::vector<cv::Mat> objects;
  for (const json& annotation : coco.at("annotations")) {
    INFO("annotation " << annotation.at("id"));
    CHECK(annotation.at("iscrowd") == 0);
    const json& segmentation = annotation.at("segmentation");
    if (segmentation.is_array()) {
      REQUIRE(!segmentation.empty());
      for (const json& flat : segmentation) CHECK(flat.size() >= 6);  // at least 3 points, as COCO needs
      CHECK(validity_problem(polygon_rings(segmentation)).empty());
    } else {
      CHECK(segmentation.at("size") == json::array({size.height, size.width}));
    }
    const cv::Mat pixels = annotation_pixels(annotation, size);
    CHECK(annotation.at("area") == cv::countNonZero(pixels));
    const cv::Rect box = cv::boundingRect(pixels);
    CHECK(annotation.at("bbox") == json::array({box.x, box.y, box.width, box.height}));
    objects.push_back(pixels);
  }
  return objects;
}

}  // namespace

TEST_CASE("COCO RLE counts run column-major from background, joining runs across columns", "[formats][coco]") {
  // A 3x3 ring in columns 1..3 of a 4x3 image: column-major it reads 000 111 101 111.
  cv::Mat mask(3, 4, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(1, 0, 3, 3)).setTo(255);
  mask.at<std::uint8_t>(1, 2) = 0;
  const json coco = json::parse(result_to_coco(exact_result(mask)));
  REQUIRE(coco.at("annotations").size() == 1);
  const json& annotation = coco["annotations"][0];
  CHECK(annotation.at("segmentation") == json::parse(R"({"counts": [3, 4, 1, 4], "size": [3, 4]})"));
  CHECK(annotation.at("area") == 8);
  CHECK(annotation.at("bbox") == json::array({1, 0, 3, 3}));
}

TEST_CASE("COCO annotations rebuild the mask's components pixel for pixel", "[formats][coco]") {
  const cv::Mat mask = test_mask();
  const json coco = json::parse(result_to_coco(exact_result(mask), CocoOptions{"masks/a.png", 7, 3, "cell", 100, -1}));
  CHECK(coco.at("images") == json::parse(R"([{"id": 7, "file_name": "masks/a.png", "width": 80, "height": 60}])"));
  CHECK(coco.at("categories")[0].at("id") == 3);
  CHECK(coco.at("categories")[0].at("name") == "cell");
  const std::vector<cv::Mat> rebuilt = check_annotations(coco, mask.size());
  const std::vector<cv::Mat> expected = components(mask);
  REQUIRE(rebuilt.size() == expected.size());
  // The round trip gives back the same objects: each rebuilt one is exactly one component.
  int rle = 0;
  for (std::size_t i = 0; i < rebuilt.size(); ++i) {
    const json& annotation = coco["annotations"][i];
    CHECK(annotation.at("id") == 100 + static_cast<int>(i));
    CHECK(annotation.at("image_id") == 7);
    CHECK(annotation.at("category_id") == 3);
    int matches = 0;
    for (const cv::Mat& component : expected) matches += same_pixels(rebuilt[i], component);
    CHECK(matches == 1);
    rle += annotation.at("segmentation").is_object();
  }
  CHECK(rle == 1);  // only the ring has a hole
}

TEST_CASE("COCO of a smoothing: the RLE and polygons partition the output mask", "[formats][coco]") {
  cv::Mat noisy = test_mask();
  cv::Mat noise(noisy.size(), CV_8UC1);
  cv::randu(noise, 0, 255);
  noisy.setTo(0, noise > 240);  // pinholes, so that the smoothing has something to do
  Options options;
  options.radius_px = 2.0;
  const Result result = smooth(noisy, options);
  const json coco = json::parse(result_to_coco(result));
  const std::vector<cv::Mat> objects = check_annotations(coco, result.mask.size());
  REQUIRE(!objects.empty());
  cv::Mat covered(result.mask.size(), CV_32S, cv::Scalar(0));
  for (const cv::Mat& object : objects) cv::add(covered, 1, covered, object);
  // Polygons rebuilt at pixel centres: this case has no cleared diagonal contact, so they are exact too.
  CHECK(cv::countNonZero(covered > 1) == 0);  // no pixel in two objects...
  CHECK(same_pixels(covered > 0, result.mask));                                 // and together the mask
}

TEST_CASE("COCO polygons are the rings as they are, RLE the mask's pixels", "[formats][coco]") {
  // smooth() may clear a pixel whose centre is inside a ring (a diagonal contact, smooth.hpp): the polygon
  // stays the curve, while area and bbox count the mask's pixels.
  cv::Mat mask(20, 20, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(4, 4, 10, 8)).setTo(255);
  Result result = exact_result(mask);
  result.mask.at<std::uint8_t>(4, 4) = 0;
  const json coco = json::parse(result_to_coco(result));
  REQUIRE(coco.at("annotations").size() == 1);
  const json& annotation = coco["annotations"][0];
  CHECK(polygon_rings(annotation.at("segmentation")).at(0).points.size() == result.contours.at(0).points.size());
  CHECK(annotation.at("area") == 79);
  CHECK(annotation.at("bbox") == json::array({4, 4, 10, 8}));
}

TEST_CASE("COCO in label mode: one annotation per label, its pixels exactly", "[formats][coco][labels]") {
  cv::Mat labels(48, 64, CV_16UC1, cv::Scalar(0));
  labels(cv::Rect(4, 4, 20, 20)).setTo(3);
  labels(cv::Rect(24, 4, 20, 20)).setTo(5);            // touches label 3
  cv::circle(labels, {40, 34}, 12, cv::Scalar(9), cv::FILLED);
  cv::circle(labels, {40, 34}, 5, cv::Scalar(2), cv::FILLED);  // label 2 inside label 9: 9 has a hole
  Options options;
  options.radius_px = 2.0;
  const LabelResult result = smooth_labels(labels, options);
  const json coco = json::parse(labels_to_coco(result));
  const std::vector<cv::Mat> objects = check_annotations(coco, labels.size());
  std::vector<int> ids;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const json& annotation = coco["annotations"][i];
    const int k = annotation.at("label");
    ids.push_back(k);
    INFO("label " << k);
    CHECK(same_pixels(objects[i], result.labels == k));
    CHECK(annotation.at("segmentation").is_object() == (k == 9));
  }
  CHECK(ids == std::vector<int>{2, 3, 5, 9});
}

TEST_CASE("labelme shapes are the rings, holes flagged in their component's group", "[formats][labelme]") {
  const cv::Mat mask = test_mask();
  const Result result = exact_result(mask);
  const json labelme = json::parse(result_to_labelme(result, LabelmeOptions{"a.png", "cell", -1}));
  CHECK(labelme.at("imagePath") == "a.png");
  CHECK(labelme.at("imageWidth") == 80);
  CHECK(labelme.at("imageHeight") == 60);
  CHECK(labelme.at("imageData").is_null());
  CHECK(labelme.at("version").get<std::string>().rfind("5.", 0) == 0);
  REQUIRE(labelme.at("shapes").size() == result.contours.size());
  std::map<int, std::vector<Contour>> groups;
  int holes = 0;
  for (const json& shape : labelme["shapes"]) {
    CHECK(shape.at("label") == "cell");
    CHECK(shape.at("shape_type") == "polygon");
    CHECK(shape.at("points").size() >= 3);
    Contour ring;
    for (const json& p : shape["points"]) ring.points.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    groups[shape.at("group_id").get<int>()].push_back(ring);
    holes += shape.at("flags").at("hole").get<bool>();
  }
  CHECK(holes == 1);
  // Each group (an outer ring with its holes) rasterizes to one component of the mask.
  const std::vector<cv::Mat> expected = components(mask);
  REQUIRE(groups.size() == expected.size());
  for (const auto& [group, rings] : groups) {
    INFO("group " << group);
    const cv::Mat pixels = rasterize(rings, mask.size());
    int matches = 0;
    for (const cv::Mat& component : expected) matches += same_pixels(pixels, component);
    CHECK(matches == 1);
  }
}

TEST_CASE("labelme in label mode names each shape by its label", "[formats][labelme][labels]") {
  cv::Mat labels(32, 32, CV_32SC1, cv::Scalar(0));
  labels(cv::Rect(2, 2, 12, 12)).setTo(4);
  labels(cv::Rect(16, 16, 12, 12)).setTo(11);
  Options options;
  options.radius_px = 2.0;
  const LabelResult result = smooth_labels(labels, options);
  const json labelme = json::parse(labels_to_labelme(result));
  REQUIRE(labelme.at("shapes").size() == result.contours.size());
  for (std::size_t i = 0; i < result.contours.size(); ++i) {
    const json& shape = labelme["shapes"][i];
    CHECK(shape.at("label") == std::to_string(result.contours[i].label));
    CHECK(shape.at("group_id") == result.contours[i].label);
  }
}

TEST_CASE("precision rounds the coordinates and is range-checked", "[formats]") {
  const Result result = smooth(test_mask());
  const json coco = json::parse(result_to_coco(result, CocoOptions{"", 1, 1, "foreground", 1, 2}));
  const json labelme = json::parse(result_to_labelme(result, LabelmeOptions{"", "foreground", 2}));
  int checked = 0;
  for (const json& annotation : coco["annotations"])
    if (annotation["segmentation"].is_array())
      for (const json& v : annotation["segmentation"][0]) {
        CHECK(std::abs(v.get<double>() * 100 - std::round(v.get<double>() * 100)) < 1e-6);  // round-off of one product
        ++checked;
      }
  for (const json& p : labelme["shapes"][0]["points"])
    CHECK(std::abs(p[0].get<double>() * 100 - std::round(p[0].get<double>() * 100)) < 1e-6);
  CHECK(checked > 0);
  CHECK_THROWS_AS(result_to_coco(result, CocoOptions{"", 1, 1, "x", 1, 18}), InvalidInput);
  CHECK_THROWS_AS(result_to_labelme(result, LabelmeOptions{"", "x", -2}), InvalidInput);
}
