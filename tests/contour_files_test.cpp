// The contour and stats writers (JSON, GeoJSON, SVG), formats by extension, atomic writes.
#include <curvesmooth/curvesmooth.hpp>

#include "support/test_support.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include <omp.h>

using namespace curvesmooth;
using namespace curvesmooth::test;
namespace fs = std::filesystem;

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

TEST_CASE("rounded contours have no repeated points and stay valid", "[io][json]") {
  // The marching triangles put points within 1e-5 px of each other where the curve passes by a mesh vertex
  // (samples/cellmigration_voronoi_otsu_t00.png had three within 3e-5 px). Rounded to 3 decimals they were one
  // point written three times: zero-length edges, which validity_problem reads as a ring touching itself.
  const Ring ring{{1, 1}, {5, 1}, {5, 5}, {3.2812662, 5.0000001}, {3.2812421, 5.0000002}, {1, 5}, {1.0000001, 1.0000003}};
  const std::vector<Contour> contours{{ring, false, -1}};
  REQUIRE(validity_problem(contours).empty());
  const nlohmann::json document = nlohmann::json::parse(contours_to_json(contours, 7, 6, 3));
  const nlohmann::json& points = document["contours"][0]["points"];
  REQUIRE(points.size() == 5);  // one of the two near points; the last, equal to the first once rounded, goes
  CHECK(points[3][0].get<double>() == 3.281);
  CHECK(points[4][0].get<double>() == 1.0);
  Ring written;
  for (const auto& p : points) written.push_back({p[0], p[1]});
  CHECK(validity_problem({{written, false, -1}}).empty());
  // Unrounded, every point is written.
  CHECK(nlohmann::json::parse(contours_to_json(contours, 7, 6))["contours"][0]["points"].size() == ring.size());
  // The other writers round the same way: GeoJSON repeats only its closing point; SVG has one L per point left.
  const nlohmann::json geo = nlohmann::json::parse(contours_to_geojson(contours, 3));
  CHECK(geo["features"][0]["geometry"]["coordinates"][0].size() == 6);
  const std::string svg = contours_to_svg(contours, 7, 6, 3);
  CHECK(std::count(svg.begin(), svg.end(), 'L') == 4);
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

// Written in pieces (each feature on its own, on all threads above 64 of them), the document is the one a single
// dump of the whole would give: parsed and dumped again it reads the same, its features in the contours' order, for
// any number of threads; and a label's MultiPolygon gathers the same rings.
TEST_CASE("GeoJSON written feature by feature is the document's own dump, on any number of threads", "[io][geojson]") {
  std::vector<Contour> contours;
  for (int k = 0; k < 150; ++k) {
    const double x = 3.0 * (k % 15), y = 3.0 * (k / 15);
    contours.push_back({{{x, y}, {x + 2.0, y + 0.1 * k}, {x + 2.0, y + 2.0}, {x + 1.0 / 3.0, y + 2.0}}, false, -1});
    if (k % 4 == 0)
      contours.push_back({{{x + 0.5, y + 0.5}, {x + 0.5, y + 1.5}, {x + 1.5, y + 1.5}}, true,
                          static_cast<int>(contours.size()) - 1});
  }
  LabelResult labelled;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    Contour contour = contours[k];
    const int label = contour.hole ? static_cast<int>(labelled.contours.back().label) : static_cast<int>(k) + 1;
    if (contour.hole) contour.parent = static_cast<int>(labelled.contours.size()) - 1;
    labelled.contours.push_back(LabelContour{contour, label});
  }
  std::string one_thread, labels_one_thread;
  const int default_threads = omp_get_max_threads();
  for (const int threads : {1, 3}) {
    INFO(threads << " threads");
    omp_set_num_threads(threads);
    for (const int precision : {-1, 2}) {
      const std::string text = contours_to_geojson(contours, precision);
      const nlohmann::ordered_json document = nlohmann::ordered_json::parse(text);
      CHECK(document.dump() + "\n" == text);
      REQUIRE(document["features"].size() == 150);
      for (std::size_t f = 1; f < 150; ++f)
        CHECK(document["features"][f]["properties"]["contour"] > document["features"][f - 1]["properties"]["contour"]);
      const std::string labels_text = label_contours_to_geojson(labelled, precision);
      const nlohmann::ordered_json labels_document = nlohmann::ordered_json::parse(labels_text);
      CHECK(labels_document.dump() + "\n" == labels_text);
      REQUIRE(labels_document["features"].size() == 150);
      for (std::size_t f = 0; f < 150; ++f)
        CHECK(labels_document["features"][f]["geometry"]["coordinates"][0] ==
              document["features"][f]["geometry"]["coordinates"]);
      if (precision != -1) continue;
      if (threads == 1) one_thread = text, labels_one_thread = labels_text;
      CHECK(text == one_thread);
      CHECK(labels_text == labels_one_thread);
    }
  }
  omp_set_num_threads(default_threads);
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
  options.radius_px = 4.0;
  const Result result = smooth(mask, options);
  const nlohmann::json stats = nlohmann::json::parse(stats_to_json(result));
  for (const char* key : {"energy", "seconds", "lambda", "vertices", "stop", "width", "height", "radius_px", "cycles"})
    CHECK(stats.contains(key));
  CHECK(stats["lambda"].get<double>() == Approx(2.0 / (4.0 / 40.0)));  // radius 4 px, p = 1/40
  CHECK(stats["radius_px"].get<double>() == Approx(4.0));
  REQUIRE(stats["cycles"].size() >= 1);
  for (const char* key :
       {"vertices", "triangles", "min_size", "energy", "steps", "solve_seconds", "remesh_seconds", "zero_plateaus"})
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
