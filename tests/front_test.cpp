// The image front end and the outputs: threshold_image, mask_contours / rasterize, draw_overlay,
// the contour and stats writers, simplify and atomic writes.
#include "front/mask_boundary.hpp"
#include "level_set/signed_distance.hpp"

#include <curvesmooth/curvesmooth.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

using namespace curvesmooth;
namespace fs = std::filesystem;

namespace {

const std::string kSamples = CURVESMOOTH_SAMPLES_DIR;

int mismatches(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat differ;
  cv::compare(a != 0, b != 0, differ, cv::CMP_NE);
  return cv::countNonZero(differ);
}

cv::Mat disk_mask(cv::Size size, cv::Point2d centre, double r) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      if (std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y) < r) mask.at<unsigned char>(y, x) = 255;
  return mask;
}

// A noisy closed ring (radial noise around a circle), counter-clockwise (positive area) unless reversed.
Ring noisy_circle(Point2 centre, double r, double amplitude, int points, unsigned seed, bool reverse = false) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  Ring ring;
  for (int k = 0; k < points; ++k) {
    const double t = 2.0 * M_PI * k / points, radius = r + noise(random);
    ring.push_back({centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)});
  }
  if (reverse) std::reverse(ring.begin(), ring.end());
  return ring;
}

double distance_to_ring(const Point2& p, const Ring& ring) {
  double best = INFINITY;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point2& a = ring[k];
    const Point2& b = ring[(k + 1) % ring.size()];
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("curvesmooth_front_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

}  // namespace

// --- threshold_image ---

TEST_CASE("a two-valued image is a mask as it is, whatever its values and type", "[front][threshold]") {
  cv::Mat shape(20, 30, CV_8UC1, cv::Scalar(0));
  cv::circle(shape, {15, 10}, 6, cv::Scalar(255), cv::FILLED);
  struct Case {
    const char* name;
    cv::Mat image;
  };
  cv::Mat bits = shape / 255, sixteen, colour, low_high;
  shape.convertTo(sixteen, CV_16U, 30000.0 / 255.0, 100.0);  // 100 and 30100
  cv::Mat red(shape.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  red.setTo(cv::Scalar(0, 0, 255), shape);  // a red disk on white: red is darker, so it is background
  shape.convertTo(low_high, CV_32F, 1.0 / 255.0, -0.5);
  const Case cases[] = {{"0/1 8-bit", bits}, {"16-bit 100/30100", sixteen}, {"float -0.5/0.5", low_high}};
  for (const Case& c : cases) {
    INFO(c.name);
    CHECK(mismatches(threshold_image(c.image), shape) == 0);
  }
  // Otsu or a fixed value would say the same for these; the rule matters when they disagree:
  ThresholdOptions fixed;
  fixed.method = ThresholdMethod::Fixed;
  fixed.value = 1000.0;  // above both values of the 0/1 image, still a mask as it is
  CHECK(mismatches(threshold_image(bits, fixed), shape) == 0);
  cv::Mat white_disk = cv::Mat(shape.size(), CV_8UC1, cv::Scalar(255)) - shape;
  CHECK(mismatches(threshold_image(red), white_disk) == 0);
  ThresholdOptions inverted;
  inverted.invert = true;
  CHECK(mismatches(threshold_image(red, inverted), shape) == 0);
}

TEST_CASE("constant images are all background when zero and all foreground otherwise", "[front][threshold]") {
  CHECK(cv::countNonZero(threshold_image(cv::Mat(4, 5, CV_8UC1, cv::Scalar(0)))) == 0);
  CHECK(cv::countNonZero(threshold_image(cv::Mat(4, 5, CV_16UC1, cv::Scalar(7)))) == 20);
  CHECK(cv::countNonZero(threshold_image(cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)))) == 1);
  ThresholdOptions inverted;
  inverted.invert = true;
  CHECK(cv::countNonZero(threshold_image(cv::Mat(4, 5, CV_8UC1, cv::Scalar(255)), inverted)) == 0);
}

TEST_CASE("Otsu agrees with OpenCV on 8 bit and gives the same mask on the same image in 16 bit",
          "[front][threshold]") {
  cv::Mat image(64, 80, CV_8UC1);
  cv::randn(image, 70, 20);
  cv::Mat bright(image.size(), CV_8UC1);
  cv::randn(bright, 170, 25);
  cv::Mat disk = disk_mask(image.size(), {40, 32}, 18);
  bright.copyTo(image, disk);
  cv::Mat expected;
  cv::threshold(image, expected, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const cv::Mat mask = threshold_image(image);
  CHECK(mismatches(mask, expected) == 0);
  cv::Mat sixteen;
  image.convertTo(sixteen, CV_16U, 257.0);  // 0..255 -> 0..65535 exactly
  CHECK(mismatches(threshold_image(sixteen), expected) == 0);
  CHECK(mismatches(mask, disk) < 0.02 * disk.total());  // the classes overlap by about 2 sigma
}

TEST_CASE("fixed, adaptive, blurred and alpha thresholds find the shape", "[front][threshold]") {
  const cv::Mat disk = disk_mask({96, 96}, {48, 48}, 20);
  // Fixed: foreground strictly above the value.
  cv::Mat ramp(1, 4, CV_8UC1);
  ramp.at<unsigned char>(0, 0) = 10, ramp.at<unsigned char>(0, 1) = 50, ramp.at<unsigned char>(0, 2) = 51,
                            ramp.at<unsigned char>(0, 3) = 200;
  ThresholdOptions fixed;
  fixed.method = ThresholdMethod::Fixed;
  fixed.value = 50;
  const cv::Mat ramp_mask = threshold_image(ramp, fixed);
  CHECK(ramp_mask.at<unsigned char>(0, 1) == 0);
  CHECK(ramp_mask.at<unsigned char>(0, 2) == 255);

  // Adaptive: a disk 40 levels above a strong left-to-right illumination gradient, which defeats
  // any global threshold.
  // The neighbourhood must be large against the shape (here sigma about 9 px against radius 10).
  const cv::Mat small_disk = disk_mask({96, 96}, {40, 48}, 10);
  cv::Mat lit(disk.size(), CV_8UC1);
  for (int y = 0; y < lit.rows; ++y)
    for (int x = 0; x < lit.cols; ++x) lit.at<unsigned char>(y, x) = static_cast<unsigned char>(20 + 2 * x);
  cv::add(lit, cv::Scalar(40), lit, small_disk);
  ThresholdOptions adaptive;
  adaptive.method = ThresholdMethod::Adaptive;
  adaptive.adaptive_block_px = 61;
  // Near the left and right sides the replicated border biases the local mean of a ramp; compare inside.
  const cv::Rect inner(12, 0, 72, 96);
  CHECK(mismatches(threshold_image(lit, adaptive)(inner), small_disk(inner)) < 0.01 * disk.total());
  cv::Mat global;
  cv::threshold(lit, global, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  CHECK(mismatches(global, small_disk) > 0.2 * disk.total());  // a global threshold cannot do it

  // Blur: salt noise on the background is gone after a pre-blur, not before.
  cv::Mat noisy(disk.size(), CV_8UC1, cv::Scalar(40));
  noisy.setTo(cv::Scalar(200), disk);
  std::mt19937 random(3);
  for (int k = 0; k < 150; ++k) noisy.at<unsigned char>(random() % 96, random() % 96) = 255;
  ThresholdOptions blurred;
  blurred.blur_sigma_px = 1.5;
  CHECK(mismatches(threshold_image(noisy, blurred), disk) < mismatches(threshold_image(noisy), disk));

  // Alpha: a shape given only by its opacity (colour constant black).
  cv::Mat bgra(disk.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  bgra.setTo(cv::Scalar(0, 0, 0, 255), disk);
  CHECK(mismatches(threshold_image(bgra), disk) == 0);
}

TEST_CASE("bad images and threshold options throw InvalidInput", "[front][threshold][errors]") {
  CHECK_THROWS_AS(threshold_image(cv::Mat()), InvalidInput);
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC(5), cv::Scalar::all(0))), InvalidInput);
  ThresholdOptions bad_block;
  bad_block.adaptive_block_px = 4;
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad_block), InvalidInput);
  ThresholdOptions bad_blur;
  bad_blur.blur_sigma_px = -1;
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad_blur), InvalidInput);
  ThresholdOptions bad_value;
  bad_value.method = ThresholdMethod::Fixed;
  bad_value.value = std::nan("");
  CHECK_THROWS_AS(threshold_image(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad_value), InvalidInput);
}

// --- the sign of psi0 and the boundary round trip, end to end from files ---

TEST_CASE("real masks from files round-trip exactly: psi0 is negative at exactly the foreground pixel centres",
          "[front][sign][end-to-end]") {
  for (const char* name :
       {"cellmigration_voronoi_otsu_t00.png", "bbbc039_crop.png", "skimage_horse.png", "noisy_shape.png"}) {
    INFO(name);
    const cv::Mat image = cv::imread(kSamples + "/" + name, cv::IMREAD_UNCHANGED);
    REQUIRE(!image.empty());
    const cv::Mat mask = threshold_image(image);
    REQUIRE(cv::countNonZero(mask) > 0);
    // Public API: the contours' even-odd raster is the mask.
    const std::vector<Contour> contours = mask_contours(mask);
    CHECK(mismatches(rasterize(contours, mask.size()), mask) == 0);
    // psi0 as the solver builds it (normalized units), evaluated at every pixel centre.
    const double pixel = 1.0 / std::max(mask.cols, mask.rows);
    const SignedDistance psi0(scaled(mask_boundary(mask), pixel));
    std::vector<Vec2> centres;
    for (int r = 0; r < mask.rows; ++r)
      for (int c = 0; c < mask.cols; ++c) centres.push_back({(c + 0.5) * pixel, (r + 0.5) * pixel});
    const std::vector<double> value = psi0.evaluate(centres);
    cv::Mat sign(mask.size(), CV_8UC1);
    for (int r = 0; r < mask.rows; ++r)
      for (int c = 0; c < mask.cols; ++c) sign.at<unsigned char>(r, c) = value[r * mask.cols + c] < 0 ? 255 : 0;
    CHECK(mismatches(sign, mask) == 0);
  }
}

TEST_CASE("mask_contours nests holes and islands and round-trips 1x1, border and random masks", "[front][boundary]") {
  cv::Mat nested(12, 12, CV_8UC1, cv::Scalar(0));
  cv::rectangle(nested, cv::Rect(1, 1, 10, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(nested, cv::Rect(3, 3, 6, 6), cv::Scalar(0), cv::FILLED);
  cv::rectangle(nested, cv::Rect(5, 5, 2, 2), cv::Scalar(255), cv::FILLED);
  const std::vector<Contour> contours = mask_contours(nested);
  REQUIRE(contours.size() == 3);
  int outer = -1, hole = -1, island = -1;
  for (int k = 0; k < 3; ++k) {
    const double area = std::abs(signed_area(contours[k].points));
    if (area == 100) outer = k;
    if (area == 36) hole = k;
    if (area == 4) island = k;
  }
  REQUIRE((outer >= 0 && hole >= 0 && island >= 0));
  CHECK(contours[hole].hole);
  CHECK(contours[hole].parent == outer);
  CHECK(!contours[island].hole);
  CHECK(contours[island].parent == hole);
  CHECK(validity_problem(contours).empty());

  CHECK(mismatches(rasterize(mask_contours(cv::Mat(1, 1, CV_8UC1, cv::Scalar(255))), {1, 1}),
                   cv::Mat(1, 1, CV_8UC1, cv::Scalar(255))) == 0);
  for (int trial = 0; trial < 10; ++trial) {
    cv::Mat noise(23, 31, CV_16UC1);
    cv::RNG(5 + trial).fill(noise, cv::RNG::UNIFORM, 0, 4);  // seeded: the same masks on every run
    const cv::Mat mask = noise > 1;  // touches the border everywhere, diagonal contacts everywhere
    INFO("trial " << trial);
    CHECK(mismatches(rasterize(mask_contours(noise > 1), mask.size()), mask) == 0);
  }
  CHECK_THROWS_AS(mask_contours(cv::Mat()), InvalidInput);
  CHECK_THROWS_AS(rasterize({}, {0, 3}), InvalidInput);
}

TEST_CASE("the smoothed mask and the smoothed contours agree at every pixel centre", "[front][smooth][sign]") {
  // Both come from the same P1 phi: the mask from its sign at pixel centres, the contours from its
  // exact zero set, so the even-odd raster of the contours is the mask.
  const cv::Mat image = cv::imread(kSamples + "/cellmigration_voronoi_otsu_t00.png", cv::IMREAD_UNCHANGED);
  REQUIRE(!image.empty());
  Options options;
  options.mesh = MeshMode::Uniform;
  options.h = 1.0 / 64.0;
  const Result result = smooth(threshold_image(image), options);
  REQUIRE(!result.contours.empty());
  CHECK(mismatches(rasterize(result.contours, result.mask.size()), result.mask) == 0);
  CHECK(validity_problem(result.contours).empty());
}

// --- overlay ---

TEST_CASE("the overlay puts a contour point (x, y) at OpenCV's (x - 0.5, y - 0.5)", "[render][overlay]") {
  const cv::Mat black(32, 32, CV_8UC1, cv::Scalar(0));
  // The pixel edge x = 10 lies between columns 9 and 10: an anti-aliased line there lights both equally.
  const Contour square{{{10, 8}, {22, 8}, {22, 24}, {10, 24}}, false, -1};
  OverlayStyle style;
  style.smoothed_colour = cv::Scalar(0, 255, 0);
  const cv::Mat overlay = draw_overlay(black, {}, {square}, style);
  REQUIRE(overlay.type() == CV_8UC3);
  REQUIRE(overlay.size() == black.size());
  const auto green = [&](int row, int column) { return static_cast<int>(overlay.at<cv::Vec3b>(row, column)[1]); };
  CHECK(green(16, 9) > 60);
  CHECK(std::abs(green(16, 9) - green(16, 10)) <= 8);
  CHECK(green(16, 8) < 10);
  CHECK(green(16, 11) < 10);
  CHECK(green(16, 16) == 0);
  // Both curves are drawn, each in its colour; 16-bit grey is scaled to 8 bit.
  cv::Mat grey16(32, 32, CV_16UC1, cv::Scalar(1000));
  grey16(cv::Rect(0, 0, 16, 32)).setTo(cv::Scalar(3000));
  const Contour other{{{4, 4}, {8, 4}, {8, 8}, {4, 8}}, false, -1};
  const cv::Mat both = draw_overlay(grey16, {other}, {square});
  const cv::Vec3b input_pixel = both.at<cv::Vec3b>(6, 3);  // on the left edge x = 4 of `other`
  CHECK(input_pixel[2] > input_pixel[0]);                  // orange-red: red over blue
  CHECK(both.at<cv::Vec3b>(2, 2) == cv::Vec3b(255, 255, 255));
  CHECK(both.at<cv::Vec3b>(2, 30) == cv::Vec3b(0, 0, 0));
  OverlayStyle big;
  big.scale = 3;
  CHECK(draw_overlay(black, {}, {square}, big).size() == cv::Size(96, 96));
  CHECK_THROWS_AS(draw_overlay(cv::Mat(), {}, {}), InvalidInput);
}

// --- writers ---

TEST_CASE("contours JSON has exactly the documented layout", "[io][json]") {
  const std::vector<Contour> contours{{{{1, 1}, {5, 1}, {5, 5}, {1, 5}}, false, -1},
                                      {{{2, 2}, {2, 3.25}, {3, 3}}, true, 0}};
  const std::string text = contours_to_json(contours, 7, 6);
  CHECK(text.rfind("{\"width\":7,\"height\":6,\"contours\":[{\"points\":[[1.0,1.0],", 0) == 0);
  const nlohmann::json document = nlohmann::json::parse(text);
  CHECK(document.size() == 3);
  CHECK(document["width"] == 7);
  CHECK(document["height"] == 6);
  REQUIRE(document["contours"].size() == 2);
  CHECK(document["contours"][0].size() == 3);
  CHECK(document["contours"][0]["hole"] == false);
  CHECK(document["contours"][0]["parent"] == -1);
  CHECK(document["contours"][1]["hole"] == true);
  CHECK(document["contours"][1]["parent"] == 0);
  CHECK(document["contours"][1]["points"][1][1].get<double>() == 3.25);
  CHECK(document["contours"][0]["points"].size() == 4);  // the closing point is not repeated
}

TEST_CASE("GeoJSON polygons have counter-clockwise closed exteriors and clockwise holes", "[io][geojson]") {
  // Rings given with the wrong orientations on purpose: the writer orients them.
  Ring outer{{0, 0}, {0, 10}, {10, 10}, {10, 0}};  // negative shoelace area as written
  Ring hole{{2, 2}, {4, 2}, {4, 4}, {2, 4}};       // positive
  Ring island{{20, 20}, {22, 20}, {22, 22}};
  const std::vector<Contour> contours{{outer, false, -1}, {hole, true, 0}, {island, false, -1}};
  const nlohmann::json document = nlohmann::json::parse(contours_to_geojson(contours));
  CHECK(document["type"] == "FeatureCollection");
  REQUIRE(document["features"].size() == 2);
  for (const nlohmann::json& feature : document["features"]) {
    CHECK(feature["type"] == "Feature");
    CHECK(feature["geometry"]["type"] == "Polygon");
    const nlohmann::json& rings = feature["geometry"]["coordinates"];
    for (std::size_t k = 0; k < rings.size(); ++k) {
      const nlohmann::json& ring = rings[k];
      REQUIRE(ring.size() >= 4);
      CHECK(ring.front() == ring.back());
      Ring written;
      for (std::size_t j = 0; j + 1 < ring.size(); ++j) written.push_back({ring[j][0], ring[j][1]});
      INFO("ring " << k);
      CHECK((signed_area(written) > 0) == (k == 0));
    }
  }
  CHECK(document["features"][0]["geometry"]["coordinates"].size() == 2);
}

TEST_CASE("SVG has one evenodd path per outer ring with its holes, and stats JSON has the documented fields",
          "[io][svg][stats]") {
  const std::vector<Contour> contours{{{{1, 1}, {9, 1}, {9, 9}, {1, 9}}, false, -1},
                                      {{{3, 3}, {3, 5}, {5, 5}, {5, 3}}, true, 0},
                                      {{{12, 1}, {14, 1}, {13, 2.5}}, false, -1}};
  const std::string svg = contours_to_svg(contours, 16, 10);
  CHECK(svg.find("viewBox=\"0 0 16 10\"") != std::string::npos);
  CHECK(svg.find("fill-rule=\"evenodd\"") != std::string::npos);
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  CHECK(paths == 2);
  CHECK(svg.find("M1 1L9 1L9 9L1 9ZM3 3L3 5L5 5L5 3Z") != std::string::npos);
  CHECK(svg.find("13 2.5") != std::string::npos);

  cv::Mat mask = disk_mask({40, 30}, {20, 15}, 9);
  Options options;
  options.mesh = MeshMode::Uniform;
  options.h = 1.0 / 40.0;
  const Result result = smooth(mask, options);
  const nlohmann::json stats = nlohmann::json::parse(stats_to_json(result));
  for (const char* key : {"energy", "seconds", "lambda", "vertices", "stop", "width", "height", "radius_px", "cycles"})
    CHECK(stats.contains(key));
  CHECK(stats["lambda"].get<double>() == Approx(2.0 / (4.0 / 40.0)));  // default radius 4 px, p = 1/40
  CHECK(stats["radius_px"].get<double>() == Approx(4.0));
  REQUIRE(stats["cycles"].size() >= 1);
  for (const char* key : {"vertices", "triangles", "min_size", "energy", "steps", "solve_seconds", "remesh_seconds"})
    CHECK(stats["cycles"][0].contains(key));
  CHECK(stats["vertices"].get<int>() > 0);
}

TEST_CASE("contour formats come from the extension", "[io]") {
  CHECK(contour_format_for("a/b.SVG") == ContourFormat::Svg);
  CHECK(contour_format_for("b.json") == ContourFormat::Json);
  CHECK(contour_format_for("b.GeoJSON") == ContourFormat::GeoJson);
  CHECK_THROWS_AS(contour_format_for("b.txt"), InvalidInput);
}

TEST_CASE("atomic writes replace only the named files and leave nothing behind on failure", "[io][atomic]") {
  const fs::path folder = fresh_folder("atomic");
  const fs::path named = folder / "out.json";
  const fs::path stale = folder / "out.json.tmp";  // somebody's file that happens to have our temporary name
  std::ofstream(named) << "old";
  std::ofstream(stale) << "keep me";
  write_files_atomically({{named.string(), "new"}, {(folder / "second.txt").string(), "2"}});
  CHECK(read_text(named) == "new");
  CHECK(read_text(folder / "second.txt") == "2");
  CHECK(read_text(stale) == "keep me");
  // The second file cannot be written: the first is not touched either, and no temporary is left.
  CHECK_THROWS_AS(write_files_atomically({{named.string(), "newer"}, {(folder / "no/such/dir.txt").string(), "x"}}),
                  IoError);
  CHECK(read_text(named) == "new");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) files += entry.is_regular_file();
  CHECK(files == 3);  // out.json, out.json.tmp (theirs), second.txt
  fs::remove_all(folder);
}

// --- simplify ---

TEST_CASE("simplify removes vertices within the tolerance and keeps close nested rings valid", "[geometry][simplify]") {
  // Alternating outer rings and holes, 1.2 px apart, each with 0.5 px noise: a tolerance of 2 px would
  // let plain Douglas-Peucker cut straight through the neighbours.
  std::vector<Contour> contours;
  for (int k = 0; k < 6; ++k) {
    const bool hole = k % 2 == 1;
    contours.push_back({noisy_circle({50, 50}, 40.0 - 1.7 * k, 0.25, 400, 10 + k, hole), hole, k - 1});
  }
  for (int k = 0; k < 40; ++k)  // small islands in the innermost hole, near each other
    contours.push_back({noisy_circle({35 + 4.0 * (k % 8), 40 + 4.0 * (k / 8)}, 1.2, 0.2, 24, 100 + k), false, 5});
  REQUIRE(validity_problem(contours).empty());
  for (double tolerance : {0.3, 1.0, 2.0, 8.0}) {
    INFO("tolerance " << tolerance);
    const std::vector<Contour> simple = simplify(contours, tolerance);
    REQUIRE(simple.size() == contours.size());
    CHECK(validity_problem(simple).empty());
    std::size_t before = 0, after = 0;
    double worst = 0.0;
    for (std::size_t r = 0; r < contours.size(); ++r) {
      before += contours[r].points.size();
      after += simple[r].points.size();
      CHECK(simple[r].points.size() >= 3);
      CHECK(simple[r].hole == contours[r].hole);
      CHECK(simple[r].parent == contours[r].parent);
      for (const Point2& p : contours[r].points) worst = std::max(worst, distance_to_ring(p, simple[r].points));
    }
    CHECK(after < before);
    CHECK(worst <= tolerance * (1 + 1e-9));  // Douglas-Peucker's bound on every removed point
  }
  CHECK(simplify(contours, 0.0).size() == contours.size());
  CHECK_THROWS_AS(simplify(contours, -1.0), InvalidInput);
}

TEST_CASE("validity_problem finds crossings, bad orientation and bad nesting", "[geometry][simplify]") {
  const Contour square{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, false, -1};
  CHECK(validity_problem({square}).empty());
  const Contour bow_tie{{{10, 0}, {14, 4}, {14, 0}, {10, 4}}, false, -1};
  CHECK(!validity_problem({bow_tie}).empty());
  const Contour crossing{{{2, 2}, {6, 2}, {6, 6}, {2, 6}}, false, -1};
  CHECK(!validity_problem({square, crossing}).empty());
  Contour reversed = square;
  std::reverse(reversed.points.begin(), reversed.points.end());
  CHECK(!validity_problem({reversed}).empty());  // outer ring with negative area
  const Contour lost_hole{{{20, 20}, {20, 21}, {21, 21}}, true, 0};
  CHECK(!validity_problem({square, lost_hole}).empty());  // its parent does not contain it
}
