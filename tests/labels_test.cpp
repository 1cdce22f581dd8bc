#include <curvesmooth/curvesmooth.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace curvesmooth;

namespace {

std::set<int> label_set(const cv::Mat& labels) {
  cv::Mat values;
  labels.convertTo(values, CV_32S);
  std::set<int> set;
  for (int r = 0; r < values.rows; ++r)
    for (int c = 0; c < values.cols; ++c) set.insert(values.at<int>(r, c));
  return set;
}

// Number of 8-connected components of the pixels of one label.
int components_of(const cv::Mat& labels32, int label) {
  cv::Mat mask = labels32 == label, components;
  return cv::connectedComponents(mask, components, 8) - 1;
}

std::vector<LabelContour> contours_of(const LabelResult& result, int label) {
  std::vector<LabelContour> out;
  for (const LabelContour& c : result.contours)
    if (c.label == label) out.push_back(c);
  return out;
}

// Every pixel of the output is exactly one label of the input, and each label's contours rasterize
// to exactly its pixels (the contours are the partition's, by construction).
void check_partition(const cv::Mat& input, const LabelResult& result) {
  REQUIRE(result.labels.type() == input.type());
  REQUIRE(result.labels.size() == input.size());
  const std::set<int> in = label_set(input), out = label_set(result.labels);
  CHECK(std::includes(in.begin(), in.end(), out.begin(), out.end()));
  cv::Mat labels32;
  result.labels.convertTo(labels32, CV_32S);
  long counted = cv::countNonZero(labels32 == result.background_label);
  for (const LabelStats& stats : result.per_label) {
    INFO("label " << stats.label);
    CHECK(stats.output_pixels == cv::countNonZero(labels32 == stats.label));
    counted += stats.output_pixels;
    std::vector<Contour> rings;
    for (const LabelContour& c : contours_of(result, stats.label)) rings.push_back(c.contour);
    const cv::Mat drawn = rasterize(rings, input.size());
    CHECK(cv::countNonZero(drawn != (labels32 == stats.label)) == 0);
  }
  CHECK(counted == static_cast<long>(input.total()));  // each pixel once
}

}  // namespace

TEST_CASE("two touching squares stay two labels with one smooth shared boundary", "[labels]") {
  // Label 1 on the left, label 2 on the right; their shared edge zigzags by one pixel every row
  // around x = 48.5. At R = 4 px the straight edge costs less than the zigzag's perimeter, and the
  // two level sets solve complementary problems there, so they meet on one straight line.
  cv::Mat input(80, 100, CV_16UC1, cv::Scalar(0));
  input(cv::Rect(16, 16, 66, 48)).setTo(2);
  input(cv::Rect(16, 16, 32, 48)).setTo(1);
  for (int r = 16; r < 64; r += 2) input.at<unsigned short>(r, 48) = 1;
  const LabelResult result = smooth_labels(input, Options{});
  check_partition(input, result);
  cv::Mat out;
  result.labels.convertTo(out, CV_32S);
  CHECK(components_of(out, 1) == 1);
  CHECK(components_of(out, 2) == 1);

  // Along the shared edge, away from the corners by 2 R, every row changes from 1 to 2 once, with no
  // background between them, within 1 px of x = 48.5 (which is column 48's centre: the pixel goes
  // either way, as the contour below passes within a few hundredths of a pixel of it).
  std::set<int> columns;
  for (int r = 24; r < 56; ++r) {
    int changes = 0;
    for (int c = 30; c < 70; ++c) {
      CHECK(out.at<int>(r, c) != 0);
      if (out.at<int>(r, c) == 1 && out.at<int>(r, c + 1) == 2) {
        ++changes;
        columns.insert(c + 1);
      }
    }
    CHECK(changes == 1);
  }
  for (const int column : columns) CHECK((column == 48 || column == 49));

  // The contour of label 1 along that edge: within 1 px of x = 48.5, and straight: the one-pixel
  // zigzag (0.5 px either side of 48.5, twice the straight length) is gone, so the points stay within
  // a quarter pixel of the line and the polyline is at most 2 % longer than the segment it spans.
  std::vector<Point2> edge;
  for (const LabelContour& c : contours_of(result, 1))
    for (const Point2& p : c.contour.points)
      if (p.x > 40 && p.y > 24 && p.y < 56) edge.push_back(p);
  REQUIRE(edge.size() > 10);
  for (const Point2& p : edge) {
    CHECK(std::abs(p.x - 48.5) <= 1.0);
    CHECK(std::abs(p.x - 48.5) <= 0.25);
  }
  std::sort(edge.begin(), edge.end(), [](const Point2& a, const Point2& b) { return a.y < b.y; });
  double length = 0.0;
  for (std::size_t k = 1; k < edge.size(); ++k) length += std::hypot(edge[k].x - edge[k - 1].x, edge[k].y - edge[k - 1].y);
  CHECK(length <= 1.02 * (edge.back().y - edge.front().y));

  // Inside the two squares' union no pixel goes to the background: the default's group (the union smoothed once
  // more) and the whole background's level set (OwnLevelSet) close the shared edge, its ends included. With the
  // background as -min_k phi_k instead (Complement), both labels round off the ends of the shared edge, where it
  // meets the background, and background opens there: why it is not the default.
  const cv::Rect union_box(16, 16, 66, 48);
  CHECK(cv::countNonZero(out(union_box) == 0) == 0);
  LabelOptions own, complement;
  own.background_rule = BackgroundRule::OwnLevelSet;
  complement.background_rule = BackgroundRule::Complement;
  const LabelResult whole = smooth_labels(input, own), sliver = smooth_labels(input, complement);
  check_partition(input, whole);
  check_partition(input, sliver);
  CHECK(cv::countNonZero(whole.labels(union_box) == 0) == 0);
  CHECK(cv::countNonZero(sliver.labels(union_box) == 0) > 0);
}

TEST_CASE("the background by touching groups: labels that do not touch are the complement rule's, bit for bit",
          "[labels]") {
  // Six noisy disks: two pairs that touch (a shared edge) and two that stand alone. Alone, a label's background is
  // -phi of the label, the complement rule's, so the lone labels come out the same to the bit (the squares above
  // show where the rules part).
  cv::Mat input(90, 150, CV_16UC1, cv::Scalar(0));
  std::mt19937 random(11);
  std::uniform_real_distribution<double> wobble(-1.0, 1.0);
  const cv::Point centre[6] = {{25, 25}, {47, 25}, {95, 30}, {117, 30}, {30, 66}, {80, 66}};
  for (int r = 0; r < input.rows; ++r)
    for (int c = 0; c < input.cols; ++c)
      for (int k = 0; k < 6; ++k)
        if (std::hypot(c + 0.5 - centre[k].x, r + 0.5 - centre[k].y) < 12.0 + wobble(random)) {
          input.at<unsigned short>(r, c) = static_cast<unsigned short>(k + 1);
          break;
        }
  LabelOptions groups, complement;
  complement.background_rule = BackgroundRule::Complement;
  const LabelResult by_groups = smooth_labels(input, groups), by_complement = smooth_labels(input, complement);
  check_partition(input, by_groups);
  // The lone labels' own pixels and contours are the same; the pairs close their shared edges.
  cv::Mat a, b;
  by_groups.labels.convertTo(a, CV_32S);
  by_complement.labels.convertTo(b, CV_32S);
  const cv::Rect lone(0, 50, 150, 40);
  CHECK(cv::countNonZero(a(lone) != b(lone)) == 0);
  for (const int label : {5, 6}) {
    const std::vector<LabelContour> x = contours_of(by_groups, label), y = contours_of(by_complement, label);
    REQUIRE(x.size() == y.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      REQUIRE(x[k].contour.points.size() == y[k].contour.points.size());
      for (std::size_t i = 0; i < x[k].contour.points.size(); ++i) {
        CHECK(x[k].contour.points[i].x == y[k].contour.points[i].x);
        CHECK(x[k].contour.points[i].y == y[k].contour.points[i].y);
      }
    }
  }
}

TEST_CASE("a label below the smoothing scale vanishes into its surroundings", "[labels]") {
  // Chan-Esedoglu (SPEC section 2): a blob of radius below 2 / lambda = R px goes. A 3 x 3 label inside
  // label 1 (equivalent radius 1.7 px) and a 3 x 3 label on the background, both at R = 4 px.
  cv::Mat input(64, 96, CV_8UC1, cv::Scalar(0));
  input(cv::Rect(8, 8, 44, 44)).setTo(1);
  input(cv::Rect(28, 28, 3, 3)).setTo(7);
  input(cv::Rect(72, 30, 3, 3)).setTo(9);
  const LabelResult result = smooth_labels(input, Options{});
  check_partition(input, result);
  CHECK(label_set(result.labels) == std::set<int>{0, 1});
  CHECK(result.labels.at<unsigned char>(29, 29) == 1);  // taken by its surroundings
  CHECK(result.labels.at<unsigned char>(31, 73) == 0);
  for (const LabelStats& stats : result.per_label)
    if (stats.label != 1) CHECK(stats.output_pixels == 0);
}

TEST_CASE("the output is a partition of pixels into input labels, for any label type", "[labels]") {
  // Voronoi cells of random seeds with arbitrary ids, some cells background: many triple junctions.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  const int width = 90, height = 70, seeds = 14;
  std::vector<cv::Point2d> seed(seeds);
  for (cv::Point2d& s : seed) s = {coordinate(random) * width, coordinate(random) * height};
  for (const int type : {CV_8UC1, CV_16UC1, CV_32SC1}) {
    INFO("type " << type);
    const int background = type == CV_32SC1 ? -1 : 0;
    cv::Mat input(height, width, type);
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) {
        int best = 0;
        for (int k = 1; k < seeds; ++k)
          if (std::hypot(seed[k].x - c, seed[k].y - r) < std::hypot(seed[best].x - c, seed[best].y - r)) best = k;
        const int id = best % 4 == 0 ? background : (type == CV_8UC1 ? 10 * best : 1000 * best - 3);
        if (type == CV_8UC1) input.at<unsigned char>(r, c) = static_cast<unsigned char>(id);
        if (type == CV_16UC1) input.at<unsigned short>(r, c) = static_cast<unsigned short>(id);
        if (type == CV_32SC1) input.at<int>(r, c) = type == CV_32SC1 && id != background ? -id : id;
      }
    for (const BackgroundRule rule :
         {BackgroundRule::TouchingGroups, BackgroundRule::OwnLevelSet, BackgroundRule::Complement}) {
      INFO("rule " << static_cast<int>(rule));
      LabelOptions options;
      options.background_label = background;
      options.background_rule = rule;
      check_partition(input, smooth_labels(input, options));
    }
  }
}

TEST_CASE("a real label image runs end to end and no touching nuclei merge", "[labels][data]") {
  // cellmigration_voronoi_otsu_t00_labels.png (tests/data/README.md): 130 x 130, 16-bit, touching cells.
  const cv::Mat input =
      cv::imread(std::string(CURVESMOOTH_TEST_DATA_DIR) + "/cellmigration_voronoi_otsu_t00_labels.png",
                 cv::IMREAD_UNCHANGED);
  REQUIRE(!input.empty());
  REQUIRE(input.type() == CV_16UC1);
  Options options;
  options.radius_px = 4.0;
  const LabelResult result = smooth_labels(input, options);
  check_partition(input, result);
  cv::Mat in32, out32;
  input.convertTo(in32, CV_32S);
  result.labels.convertTo(out32, CV_32S);
  // Above the smoothing scale = contains a disk of radius 1.25 R (largest inscribed disk from the
  // distance transform; a lone disk survives when r > R, SPEC section 2); it must survive as one
  // connected region of its own. In this image that is every one of its 9 cells.
  int above = 0;
  for (const LabelStats& stats : result.per_label) {
    cv::Mat inside = in32 == stats.label, distance;
    cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    double inradius = 0.0;
    cv::minMaxLoc(distance, nullptr, &inradius);
    if (inradius < 1.25 * options.radius_px) continue;
    ++above;
    INFO("label " << stats.label << " inradius " << inradius);
    CHECK(stats.output_pixels > 0);
    CHECK(components_of(out32, stats.label) == 1);
    // It stays where it was: most of its output pixels were its own.
    const int kept = cv::countNonZero((in32 == stats.label) & (out32 == stats.label));
    CHECK(kept >= 0.9 * stats.output_pixels);
  }
  CHECK(above == 9);
  // Smoothing the union instead merges touching cells: fewer components than surviving labels.
  cv::Mat components;
  const int union_components = cv::connectedComponents(smooth(input, options).mask, components, 8) - 1;
  int survivors = 0;
  for (const LabelStats& stats : result.per_label) survivors += stats.output_pixels > 0;
  CHECK(union_components < survivors);

  // The writers: every contour carries its label, GeoJSON features too.
  const nlohmann::json json = nlohmann::json::parse(label_contours_to_json(result));
  CHECK(json["width"] == 130);
  REQUIRE(json["contours"].size() == result.contours.size());
  for (std::size_t k = 0; k < result.contours.size(); ++k) CHECK(json["contours"][k]["label"] == result.contours[k].label);
  const nlohmann::json geojson = nlohmann::json::parse(label_contours_to_geojson(result));
  std::set<int> feature_labels;
  for (const auto& feature : geojson["features"]) feature_labels.insert(feature["properties"]["label"].get<int>());
  CHECK(static_cast<int>(feature_labels.size()) == survivors);
  const nlohmann::json stats = nlohmann::json::parse(label_stats_to_json(result));
  CHECK(stats["labels_out"] == survivors);
  const cv::Mat overlay = draw_label_overlay(input, input, result);
  CHECK(overlay.type() == CV_8UC3);
  CHECK(overlay.size() == input.size());
}

TEST_CASE("label images: bad input is rejected with a message", "[labels][errors]") {
  CHECK_THROWS_AS(smooth_labels(cv::Mat(), Options{}), InvalidInput);
  CHECK_THROWS_AS(smooth_labels(cv::Mat(8, 8, CV_32FC1, cv::Scalar(1)), Options{}), InvalidInput);
  CHECK_THROWS_AS(smooth_labels(cv::Mat(8, 8, CV_8UC3, cv::Scalar(1)), Options{}), InvalidInput);
  LabelOptions options;
  options.background_label = 300;
  CHECK_THROWS_AS(smooth_labels(cv::Mat(8, 8, CV_8UC1, cv::Scalar(1)), options), InvalidInput);
  // All background: output = input, no contours.
  const cv::Mat empty(16, 16, CV_16UC1, cv::Scalar(0));
  const LabelResult result = smooth_labels(empty, Options{});
  CHECK(cv::countNonZero(result.labels) == 0);
  CHECK(result.contours.empty());
}

TEST_CASE("label GeoJSON: one MultiPolygon per label, and shared edges with the same points on both sides",
          "[labels][geojson]") {
  // Labels 1 and 2 meet along a wavy line; label 3 is in two pieces. Crops of different origins used to give
  // the shared edge points that differed in the last bits (slivers of 1e-15 px^2).
  cv::Mat labels(70, 90, CV_16UC1, cv::Scalar(0));
  for (int y = 8; y < 62; ++y)
    for (int x = 6; x < 60; ++x) {
      const double boundary = 30.0 + 5.0 * std::sin(y / 6.0);
      labels.at<unsigned short>(y, x) = x + 0.5 < boundary ? 1 : 2;
    }
  cv::rectangle(labels, cv::Rect(70, 10, 12, 12), cv::Scalar(3), cv::FILLED);
  cv::rectangle(labels, cv::Rect(70, 45, 12, 12), cv::Scalar(3), cv::FILLED);
  const LabelResult result = smooth_labels(labels, Options{});

  const nlohmann::json geojson = nlohmann::json::parse(label_contours_to_geojson(result));
  REQUIRE(geojson["features"].size() == 3);
  std::map<int, nlohmann::json> by_label;
  for (const auto& feature : geojson["features"]) {
    CHECK(feature["geometry"]["type"] == "MultiPolygon");
    by_label[feature["properties"]["label"].get<int>()] = feature["geometry"]["coordinates"];
  }
  CHECK(by_label[1].size() == 1);
  CHECK(by_label[3].size() == 2);  // two pieces, one feature

  // Directed edges of each label's rings, as exact doubles.
  using Point = std::pair<double, double>;
  const auto edges_of = [&](int label) {
    std::set<std::pair<Point, Point>> edges;
    for (const LabelContour& c : result.contours) {
      if (c.label != label) continue;
      const auto& p = c.contour.points;
      for (std::size_t k = 0; k < p.size(); ++k)
        edges.insert({{p[k].x, p[k].y}, {p[(k + 1) % p.size()].x, p[(k + 1) % p.size()].y}});
    }
    return edges;
  };
  const auto one = edges_of(1), two = edges_of(2);
  // An edge of label 1 away from the background (x well inside the shapes' span) is on the shared line; it must
  // be label 2's edge reversed, to the bit.
  int shared = 0;
  for (const auto& [a, b] : one) {
    const bool interior = a.second > 12 && a.second < 58 && b.second > 12 && b.second < 58 && a.first > 20 &&
                          a.first < 40;
    if (!interior) continue;
    ++shared;
    INFO("edge (" << a.first << ", " << a.second << ") -> (" << b.first << ", " << b.second << ")");
    CHECK(two.count({b, a}) == 1);
  }
  CHECK(shared > 60);  // the shared line is about 50 px long, a point every pixel or less

  // Rounded, the writers give each coordinate at most `precision` decimals, the same on both sides of a shared
  // edge (rounding is a function of the value), and refuse a precision outside -1 to 17.
  for (const int precision : {0, 2}) {
    const double scale = std::pow(10.0, precision);
    const auto rounded = [&](double v) { return std::round(v * scale) / scale; };
    const nlohmann::json json = nlohmann::json::parse(label_contours_to_json(result, precision));
    REQUIRE(json["contours"].size() == result.contours.size());
    // Each ring's points rounded, less those that rounding made equal to the one before (cyclically: a repeated
    // point is a zero-length edge).
    for (std::size_t k = 0; k < result.contours.size(); ++k) {
      std::vector<std::pair<double, double>> expected;
      for (const Point2& p : result.contours[k].contour.points) {
        const std::pair<double, double> q{rounded(p.x), rounded(p.y)};
        if (expected.empty() || q != expected.back()) expected.push_back(q);
      }
      while (expected.size() > 1 && expected.back() == expected.front()) expected.pop_back();
      const nlohmann::json& points = json["contours"][k]["points"];
      REQUIRE(points.size() == expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        CHECK(points[i][0].get<double>() == expected[i].first);
        CHECK(points[i][1].get<double>() == expected[i].second);
      }
    }
    std::set<std::pair<double, double>> written;
    const nlohmann::json written_geojson = nlohmann::json::parse(label_contours_to_geojson(result, precision));
    for (const auto& feature : written_geojson["features"])
      for (const auto& polygon : feature["geometry"]["coordinates"])
        for (const auto& ring : polygon)
          for (const auto& point : ring) written.insert({point[0].get<double>(), point[1].get<double>()});
    for (const LabelContour& c : result.contours)
      for (const Point2& p : c.contour.points) CHECK(written.count({rounded(p.x), rounded(p.y)}) == 1);
  }
  CHECK_THROWS_AS(label_contours_to_json(result, 18), InvalidInput);
  CHECK_THROWS_AS(label_contours_to_geojson(result, -2), InvalidInput);
}

TEST_CASE("simplifying a partition keeps shared edges shared and labels apart", "[labels][simplify]") {
  cv::Mat labels(70, 90, CV_16UC1, cv::Scalar(0));
  for (int y = 8; y < 62; ++y)
    for (int x = 6; x < 80; ++x) {
      const double first = 30.0 + 5.0 * std::sin(y / 6.0), second = 55.0 + 4.0 * std::cos(y / 5.0);
      labels.at<unsigned short>(y, x) = x + 0.5 < first ? 1 : x + 0.5 < second ? 2 : 3;
    }
  const LabelResult result = smooth_labels(labels, Options{});
  for (const double tolerance : {0.25, 1.0, 3.0}) {
    INFO("tolerance " << tolerance);
    const LabelResult simple = simplify(result, tolerance);
    REQUIRE(simple.contours.size() == result.contours.size());
    std::size_t before = 0, after = 0;
    for (std::size_t k = 0; k < result.contours.size(); ++k) {
      before += result.contours[k].contour.points.size();
      after += simple.contours[k].contour.points.size();
      CHECK(simple.contours[k].label == result.contours[k].label);
    }
    CHECK(after < before / 2);
    // Every pixel centre lies in at most one label's simplified rings: no overlap, and no gap opens between
    // two labels (a pixel inside the union before is inside some label after, away from the outer border).
    std::map<int, std::vector<Contour>> per_label;
    for (const LabelContour& c : simple.contours) per_label[c.label].push_back(c.contour);
    cv::Mat count(labels.size(), CV_8UC1, cv::Scalar(0));
    for (const auto& [label, rings] : per_label) {
      CHECK(validity_problem(rings).empty());
      count += rasterize(rings, labels.size()) / 255;
    }
    double most = 0.0;
    cv::minMaxLoc(count, nullptr, &most);
    CHECK(most == 1.0);
    cv::Mat inner = count(cv::Rect(12, 14, 62, 42));
    CHECK(cv::countNonZero(inner == 0) == 0);
  }
  CHECK_THROWS_AS(simplify(result, -1.0), InvalidInput);
}
