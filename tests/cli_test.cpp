// The command line, run as users run it: the built binary, its exit statuses, its messages and the
// files it leaves. Each test works in a fresh folder of its own; runs use a uniform mesh with a
// coarse h where the mesh does not matter, so the suite stays fast.
#include <curvesmooth/curvesmooth.hpp>

#include "huge_pages.hpp"
#include "support/test_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using curvesmooth::test::mismatches;
using curvesmooth::test::cpu_seconds;
using curvesmooth::test::read_text;

namespace {

const std::string kCli = CURVESMOOTH_CLI;
const std::string kSamples = CURVESMOOTH_SAMPLES_DIR;

struct Run {
  int status = -1;
  std::string err;  // stderr
  std::string out;  // stdout
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
};

std::string quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A fresh working folder per test case, removed at the end.
class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(fs::temp_directory_path() / ("curvesmooth_cli_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() { fs::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

  /// Runs the CLI with `arguments` (already quoted where needed) inside this folder.
  Run run(const std::string& arguments) const {
    const std::string err = (path_ / ".stderr").string();
    const std::string command = "cd " + quote(path_.string()) + " && " + quote(kCli) + " " + arguments + " > " +
                                quote((path_ / ".stdout").string()) + " 2> " + quote(err);
    const int raw = std::system(command.c_str());
    Run result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.err = read_text(err);
    result.out = read_text(path_ / ".stdout");
    fs::remove(err);
    fs::remove(path_ / ".stdout");
    return result;
  }
  std::string out() const { return read_text(path_ / ".stdout"); }

  /// File names in the folder (not hidden), sorted.
  std::vector<std::string> files(const std::string& sub = "") const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_ / sub))
      if (entry.path().filename().string()[0] != '.') names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

cv::Mat disks_mask(cv::Size size, const std::vector<cv::Vec3d>& disks) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      for (const cv::Vec3d& d : disks)
        if (std::hypot(x + 0.5 - d[0], y + 0.5 - d[1]) < d[2]) mask.at<unsigned char>(y, x) = 255;
  return mask;
}

// Every error is exactly one line "curvesmooth: error: ..." that contains `names`.
void check_one_error_line(const Run& run, const std::string& names) {
  const std::vector<std::string> lines = run.lines();
  INFO(run.err);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("curvesmooth: error: ", 0) == 0);
  CHECK(lines[0].find(names) != std::string::npos);
}

const std::string kFast = " --mesh uniform --h 0.03125 -q";  // 32 triangles across the image

// The "contours" of a contours JSON file (the CLI's --contours FILE.json), as the library's Contour.
std::vector<curvesmooth::Contour> contours_of(const nlohmann::json& document) {
  std::vector<curvesmooth::Contour> contours;
  for (const nlohmann::json& c : document["contours"]) {
    curvesmooth::Contour contour;
    for (const nlohmann::json& p : c["points"]) contour.points.push_back({p[0].get<double>(), p[1].get<double>()});
    contour.hole = c["hole"];
    contour.parent = c["parent"];
    contours.push_back(std::move(contour));
  }
  return contours;
}

}  // namespace

TEST_CASE("the help and version flags exit 0 and print to stdout", "[cli][status]") {
  Folder folder("help");
  Run help = folder.run("--help");
  CHECK(help.status == 0);
  Run version = folder.run("--version");
  CHECK(version.status == 0);
  CHECK(version.err.empty());
}

TEST_CASE("bad usage and bad values exit 2 with one line naming the problem", "[cli][status][errors]") {
  Folder folder("usage");
  cv::imwrite(folder / "in.png", disks_mask({20, 20}, {{10, 10, 5}}));
  struct Case {
    const char* arguments;
    const char* names;
  };
  const Case cases[] = {
      {"in.png -o out.png --bogus", "--bogus"},
      {"in.png", "--output"},
      {"-o out.png", "INPUT"},
      {"in.png -o out.png --lambda -3", "--lambda"},
      {"in.png -o out.png --lambda nan", "--lambda"},
      {"in.png -o out.png --lambda 0", "--lambda"},
      {"in.png -o out.png --radius 0", "--radius"},
      {"in.png -o out.png --radius inf", "--radius"},
      {"in.png -o out.png --radius 2 --lambda 5", "--lambda"},
      {"in.png -o out.png --h 0", "--h"},
      {"in.png -o out.png --min-size 0", "--min-size"},
      {"in.png -o out.png --min-size nan", "--min-size"},
      {"in.png -o out.png --min-size 0.09", "--min-size"},   // issue 18: 1e-300 ran for 97 s
      {"in.png -o out.png --min-size 1e-300", "--min-size"},
      {"in.png -o out.jpg", "lossy"},                        // issue 18: 16 grey levels in a mask
      {"in.png -o out.JPEG", "lossy"},
      {"in.png -o out.webp", "lossy"},
      {"in.png -o out.jp2", "lossy"},
      {"in.png -o out.png --polish -1", "--polish"},
      {"in.png -o out.png --polish 100", "--polish"},
      {"in.png -o out.png --model tvl2", "--model"},
      {"in.png -o out.png --model paper --polish 2", "--polish"},
      {"in.png -o out.png --data-sigma -0.5", "--data-sigma"},
      {"in.png -o out.png --data-sigma 20", "--data-sigma"},
      {"in.png -o out.png --model paper --data-sigma 1", "--data-sigma"},
      {"in.png -o out.png --corners --data-sigma 1", "--data-sigma"},
      {"in.png -o out.png --mesh triangles", "--mesh"},
      {"in.png -o out.png --scheme slow", "--scheme"},
      {"in.png -o out.png --threshold bright", "--threshold"},
      {"in.png -o out.png --simplify -1", "--simplify"},
      {"in.png -o out.png --jobs -2", "--jobs"},
      {"in.png -o out.txt", "out.txt"},
      {"in.png -o out.png --contours c.txt", "c.txt"},
      {"in.png -o no/such/folder/out.png", "no/such/folder"},
      {"in.png -o in.png", "input"},
      {"in.png -o out.png --overlay out.png", "same file"},
  };
  for (const Case& c : cases) {
    INFO(c.arguments);
    const Run run = folder.run(c.arguments);
    CHECK(run.status == 2);
    check_one_error_line(run, c.names);
  }
  CHECK(folder.files() == std::vector<std::string>{"in.png"});  // nothing written, input untouched
}

TEST_CASE("a missing, unreadable or non-image input exits 3 naming the file", "[cli][status][errors]") {
  Folder folder("input");
  std::ofstream(folder / "text.png") << "this is not a PNG";
  std::ofstream(folder / "empty.png");
  // A truncated PNG: the first half of a real one.
  const std::string real = read_text(kSamples + "/bbbc039_crop.png");
  std::ofstream(folder / "half.png", std::ios::binary) << real.substr(0, real.size() / 2);
  for (const char* name : {"missing.png", "text.png", "empty.png", "half.png"}) {
    INFO(name);
    const Run run = folder.run(std::string(name) + " -o out.png");
    CHECK(run.status == 3);
    check_one_error_line(run, name);
  }
  if (::geteuid() != 0) {  // root reads everything
    std::ofstream(folder / "locked.png") << real;
    fs::permissions(folder / "locked.png", fs::perms::none);
    const Run run = folder.run("locked.png -o out.png");
    CHECK(run.status == 3);
    check_one_error_line(run, "locked.png");
  }
  CHECK(!fs::exists(folder / "out.png"));
}

TEST_CASE("a failure while writing exits 4 and leaves no file, half-written or other", "[cli][status][atomic]") {
  Folder folder("write");
  cv::imwrite(folder / "in.png", disks_mask({24, 24}, {{12, 12, 7}}));
  fs::create_directories(folder / "taken.png");  // the mask's name is taken by a folder
  const Run run = folder.run("in.png -o taken.png --overlay overlay.png --contours c.json --stats s.json" + kFast);
  CHECK(run.status == 4);
  check_one_error_line(run, "taken.png");
  // The other outputs were ready too, but none is written when one cannot be.
  CHECK(folder.files() == std::vector<std::string>{"in.png", "taken.png"});
  CHECK(fs::is_empty(folder / "taken.png"));
}

TEST_CASE("outputs replace only the named files, and a failed run leaves existing outputs alone", "[cli][atomic]") {
  Folder folder("atomic");
  const cv::Mat mask = disks_mask({40, 30}, {{20, 15, 9}});
  cv::imwrite(folder / "in.png", mask);
  std::ofstream(folder / "out.png") << "previous result";
  std::ofstream(folder / "out.png.tmp") << "a file of the user's";
  std::ofstream(folder / "bad.png") << "not an image";
  // A failed run (bad input) does not touch the existing output.
  CHECK(folder.run("bad.png -o out.png" + kFast).status == 3);
  CHECK(read_text(folder / "out.png") == "previous result");
  // A good run replaces it, and only it; the user's .tmp file survives.
  const Run run = folder.run("in.png -o out.png --contours c.svg" + kFast);
  CHECK(run.status == 0);
  CHECK(run.err.empty());  // --quiet
  CHECK(read_text(folder / "out.png.tmp") == "a file of the user's");
  CHECK(folder.files() == std::vector<std::string>{"bad.png", "c.svg", "in.png", "out.png", "out.png.tmp"});
  const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
  REQUIRE(!out.empty());
  CHECK(out.type() == CV_8UC1);
  CHECK(out.size() == mask.size());
}

TEST_CASE("folder mode processes the good files, reports the corrupt one, and exits non-zero", "[cli][folder]") {
  Folder folder("batch");
  fs::create_directories(folder / "in");
  for (int k = 0; k < 4; ++k)
    cv::imwrite(folder / ("in/good" + std::to_string(k) + ".png"),
                disks_mask({32, 24}, {{8.0 + 4 * k, 12, 6}, {26, 8, 3}}));
  std::ofstream(folder / "in/corrupt.png") << "\x89PNG but nothing else";
  std::ofstream(folder / "in/README.txt") << "not an image name: skipped";
  const Run run = folder.run("in -o out --overlay out --contours out --contours-format geojson --stats out --jobs 2" +
                             std::string(" --mesh uniform --h 0.0625"));
  CHECK(run.status == 3);
  INFO(run.err);
  // Progress for the good files, one error line for the corrupt one, and a summary naming it.
  const std::vector<std::string> lines = run.lines();
  int errors = 0, progress = 0;
  for (const std::string& line : lines) {
    if (line.rfind("curvesmooth: error: ", 0) == 0) {
      ++errors;
      CHECK(line.find("corrupt.png") != std::string::npos);
    } else if (line.find("good") != std::string::npos && line.find("/5]") != std::string::npos) {
      ++progress;
    }
  }
  CHECK(errors == 2);  // the file's own line and the summary
  CHECK(progress == 4);
  CHECK(run.err.find("1 of 5 files failed") != std::string::npos);
  std::vector<std::string> expected;
  for (int k = 0; k < 4; ++k) {
    const std::string base = "good" + std::to_string(k);
    for (const char* suffix : {".contours.geojson", ".overlay.png", ".png", ".stats.json"})
      expected.push_back(base + suffix);
  }
  std::sort(expected.begin(), expected.end());
  CHECK(folder.files("out") == expected);
  // Each good output is a real, complete result.
  const nlohmann::json geojson = nlohmann::json::parse(read_text(folder / "out/good2.contours.geojson"));
  CHECK(geojson["type"] == "FeatureCollection");
  CHECK(!geojson["features"].empty());
  // The output folder may not be the input folder (outputs would mix with inputs).
  const Run same = folder.run("in -o in" + kFast);
  CHECK(same.status == 2);
  check_one_error_line(same, "input folder");
}

TEST_CASE("all-background, all-foreground and 1x1 masks come back unchanged with exit 0", "[cli][edge]") {
  Folder folder("trivial");
  struct Case {
    const char* name;
    cv::Mat mask;
  };
  const Case cases[] = {{"background.png", cv::Mat(30, 40, CV_8UC1, cv::Scalar(0))},
                        {"foreground.png", cv::Mat(30, 40, CV_8UC1, cv::Scalar(255))},
                        {"pixel_on.png", cv::Mat(1, 1, CV_8UC1, cv::Scalar(255))},
                        {"pixel_off.png", cv::Mat(1, 1, CV_8UC1, cv::Scalar(0))}};
  for (const Case& c : cases) {
    INFO(c.name);
    cv::imwrite(folder / c.name, c.mask);
    const Run run =
        folder.run(std::string(c.name) + " -o out.png --overlay ov.png --contours c.json --stats s.json -q");
    CHECK(run.status == 0);
    CHECK(run.err.empty());
    const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
    REQUIRE(!out.empty());
    CHECK(mismatches(out, c.mask) == 0);
    const nlohmann::json contours = nlohmann::json::parse(read_text(folder / "c.json"));
    CHECK(contours["width"] == c.mask.cols);
    CHECK(contours["contours"].size() == (cv::countNonZero(c.mask) > 0 ? 1u : 0u));
    CHECK(cv::imread(folder / "ov.png").size() == c.mask.size());
  }
}

TEST_CASE("the radius rule: disks of radius 0.7 R vanish and disks of 1.4 R stay", "[cli][analytic]") {
  // Chan-Esedoglu (SPEC 2): a lone disk is kept iff r > 2 / lambda = R pixels. 30% and 40% margins
  // keep mesh and rasterization error (about a pixel here) from flipping the verdict.
  Folder folder("radius");
  const double R = 8.0;
  const cv::Mat mask = disks_mask({112, 56}, {{24, 28, 0.7 * R}, {76, 28, 1.4 * R}});
  cv::imwrite(folder / "disks.png", mask);
  const Run run = folder.run("disks.png -o out.png --radius 8 --mesh uniform --h 0.00892857 -q");  // h = 1 px
  REQUIRE(run.status == 0);
  const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
  REQUIRE(!out.empty());
  CHECK(cv::countNonZero(out(cv::Rect(0, 0, 50, 56))) == 0);  // the small disk is gone
  const double area = cv::countNonZero(out(cv::Rect(50, 0, 62, 56)));
  const double radius = std::sqrt(area / M_PI);
  CHECK(radius == Approx(1.4 * R).margin(1.0));  // a disk above 2 / lambda is a fixed point; 1 px for the raster
}

TEST_CASE("a real mask goes through the whole pipeline with consistent outputs", "[cli][end-to-end]") {
  Folder folder("real");
  const std::string input = kSamples + "/cellmigration_voronoi_otsu_t00.png";
  const Run run = folder.run(
      quote(input) + " -o out.png --overlay ov.png --contours c.json --stats s.json --mesh uniform --h 0.015625");
  REQUIRE(run.status == 0);
  const cv::Mat in = cv::imread(input, cv::IMREAD_UNCHANGED);
  const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
  REQUIRE(out.size() == in.size());
  REQUIRE(out.type() == CV_8UC1);
  cv::Mat not_binary = (out != 0) & (out != 255);
  CHECK(cv::countNonZero(not_binary) == 0);
  // Smoothing at the radius read from it moves the boundary, it does not replace the shapes: IoU with the input.
  const double intersection = cv::countNonZero((in != 0) & (out != 0));
  const double uni = cv::countNonZero((in != 0) | (out != 0));
  CHECK(intersection / uni > 0.9);

  // The contours file describes the mask: its even-odd raster is the output mask.
  const nlohmann::json document = nlohmann::json::parse(read_text(folder / "c.json"));
  CHECK(document["width"] == in.cols);
  CHECK(document["height"] == in.rows);
  const std::vector<curvesmooth::Contour> contours = contours_of(document);
  REQUIRE(!contours.empty());
  CHECK(curvesmooth::validity_problem(contours).empty());
  // Coordinates are rounded to 3 decimals: a pixel centre within 0.0005 px of the curve may change sides.
  CHECK(mismatches(curvesmooth::rasterize(contours, in.size()), out) <= 2);

  const nlohmann::json stats = nlohmann::json::parse(read_text(folder / "s.json"));
  CHECK(stats["energy"].get<double>() > 0);
  CHECK(stats["seconds"].get<double>() > 0);
  // The default reads the radius from the mask (2 to 16 px), and lambda is 2 / (R * pixel).
  CHECK(stats["radius_auto"] == true);
  const double radius = stats["radius_px"].get<double>();
  CHECK(radius >= 2.0);
  CHECK(radius <= 16.0);
  CHECK(stats["lambda"].get<double>() == Approx(2.0 / (radius / 130.0)));
  CHECK(stats["vertices"].get<int>() > 0);
  REQUIRE(!stats["cycles"].empty());
  CHECK(stats["cycles"][0]["triangles"].get<int>() > 0);
  CHECK(stats["model"] == "polished");  // the default model (issue 8)
  // At most 1.5 R.
  CHECK(stats["polish_px"].get<double>() == Approx(std::min(curvesmooth::Options{}.polish_px, 1.5 * radius)));
  CHECK(stats["polish_guard_points"].get<int>() > 0);  // Voronoi cells meet at sharp corners: the polish holds off
  CHECK(stats["data_sigma_px"].get<double>() == Approx(std::min(curvesmooth::Options{}.data_sigma_px, radius / 4)));

  const cv::Mat overlay = cv::imread(folder / "ov.png", cv::IMREAD_UNCHANGED);
  CHECK(overlay.size() == in.size());
  CHECK(overlay.type() == CV_8UC3);
  // The one-line summary on stderr (not quiet) names the input.
  CHECK(run.err.find("cellmigration_voronoi_otsu_t00.png") != std::string::npos);
  CHECK(run.err.find("error") == std::string::npos);
}

TEST_CASE("simplifying cuts vertices and keeps the geometry valid, in SVG and GeoJSON", "[cli][simplify]") {
  Folder folder("simplify");
  const std::string input = kSamples + "/noisy_shape.png";
  const std::string common = " --mesh uniform --h 0.0125 -q";
  REQUIRE(folder.run(quote(input) + " -o a.png --contours full.json" + common).status == 0);
  REQUIRE(folder.run(quote(input) + " -o b.png --contours simple.json --simplify 1.5" + common).status == 0);
  REQUIRE(folder.run(quote(input) + " -o c.png --contours simple.geojson --simplify 1.5" + common).status == 0);
  REQUIRE(folder.run(quote(input) + " -o d.png --contours simple.svg --simplify 1.5" + common).status == 0);
  const auto load = [&](const std::string& name) {
    return contours_of(nlohmann::json::parse(read_text(folder / name)));
  };
  const std::vector<curvesmooth::Contour> full = load("full.json"), simple = load("simple.json");
  REQUIRE(full.size() == simple.size());
  std::size_t before = 0, after = 0;
  for (std::size_t k = 0; k < full.size(); ++k) before += full[k].points.size(), after += simple[k].points.size();
  CHECK(after * 3 < before);
  CHECK(curvesmooth::validity_problem(simple).empty());
  const nlohmann::json geojson = nlohmann::json::parse(read_text(folder / "simple.geojson"));
  CHECK(!geojson["features"].empty());
  CHECK(read_text(folder / "simple.svg").find("<path d=\"M") != std::string::npos);
}

TEST_CASE("shapes on the border, thousands of components, 16-bit and colour inputs all work", "[cli][edge]") {
  Folder folder("inputs");
  // Half-disks cut by the image border, and a full-height bar along the left side.
  cv::Mat border = disks_mask({60, 40}, {{0, 20, 12}, {60, 0, 10}});
  border(cv::Rect(0, 0, 3, 40)).setTo(255);
  cv::imwrite(folder / "border.png", border);
  Run run = folder.run("border.png -o border_out.png --contours border.json --radius 3 --mesh uniform --h 0.02 -q");
  CHECK(run.status == 0);
  const cv::Mat border_out = cv::imread(folder / "border_out.png", cv::IMREAD_UNCHANGED);
  CHECK(border_out.at<unsigned char>(20, 0) == 255);  // still touching the left side
  CHECK(border_out.at<unsigned char>(0, 59) == 255);  // and the top-right corner
  CHECK(mismatches(border_out, border) < 0.05 * border.total());

  // 2500 components: 2x2 squares every 4 px. With radius 1 px they survive (rounded); all in one go.
  cv::Mat many(200, 200, CV_8UC1, cv::Scalar(0));
  for (int y = 1; y < 200; y += 4)
    for (int x = 1; x < 200; x += 4) many(cv::Rect(x, y, 2, 2)).setTo(255);
  cv::imwrite(folder / "many.png", many);
  run = folder.run("many.png -o many_out.png --contours many.json --radius 0.8 --mesh uniform --h 0.0025 -q");
  REQUIRE(run.status == 0);
  const nlohmann::json many_contours = nlohmann::json::parse(read_text(folder / "many.json"));
  CHECK(many_contours["contours"].size() == 2500);

  // A 16-bit grey image (Otsu on 16 bit) and a colour image.
  cv::Mat noise(48, 64, CV_16UC1);
  cv::randu(noise, 0, 3000);  // many grey levels: not a mask, so Otsu decides
  cv::Mat grey(48, 64, CV_16UC1, cv::Scalar(9000));
  cv::circle(grey, {32, 24}, 14, cv::Scalar(40000), cv::FILLED);
  grey += noise;
  cv::imwrite(folder / "grey16.png", grey);
  cv::Mat colour(48, 64, CV_8UC3, cv::Scalar(20, 30, 40));
  cv::circle(colour, {32, 24}, 14, cv::Scalar(200, 180, 160), cv::FILLED);
  cv::imwrite(folder / "colour.png", colour);
  for (const char* name : {"grey16.png", "colour.png"}) {
    INFO(name);
    run = folder.run(std::string(name) + " -o out.png --overlay ov.png" + kFast);
    CHECK(run.status == 0);
    const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
    REQUIRE(!out.empty());
    const double radius = std::sqrt(cv::countNonZero(out) / M_PI);
    CHECK(radius == Approx(14.5).margin(1.5));  // cv::circle's radius 14 covers about 14.5 px
  }
  // --invert swaps foreground and background.
  run = folder.run("colour.png -o inverted.png --invert" + kFast);
  CHECK(run.status == 0);
  const cv::Mat inverted = cv::imread(folder / "inverted.png", cv::IMREAD_UNCHANGED);
  CHECK(inverted.at<unsigned char>(24, 32) == 0);
  CHECK(inverted.at<unsigned char>(2, 2) == 255);
}

TEST_CASE("label mode (--labels) smooths a 16-bit label image label by label, and without it the image is "
          "thresholded",
          "[cli][labels]") {
  Folder folder("labels");
  // Two touching squares (ids 300 and 7) and a 3 x 3 label (id 12) below the 4 px smoothing scale.
  cv::Mat labels(64, 96, CV_16UC1, cv::Scalar(0));
  labels(cv::Rect(12, 12, 32, 36)).setTo(300);
  labels(cv::Rect(44, 12, 32, 36)).setTo(7);
  labels(cv::Rect(84, 54, 3, 3)).setTo(12);
  REQUIRE(cv::imwrite(folder / "labels.png", labels));
  const Run run = folder.run("labels.png --labels -o out.png --overlay ov.png --contours c.json --stats s.json -q");
  INFO(run.err);
  REQUIRE(run.status == 0);
  const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
  REQUIRE(out.type() == CV_16UC1);
  CHECK(cv::countNonZero(out == 300) > 900);
  CHECK(cv::countNonZero(out == 7) > 900);
  CHECK(cv::countNonZero(out == 12) == 0);
  CHECK(cv::countNonZero((out != 0) & (out != 7) & (out != 300)) == 0);
  const nlohmann::json contours = nlohmann::json::parse(read_text(folder / "c.json"));
  REQUIRE(contours["contours"].size() == 2);
  CHECK(contours["contours"][0]["label"] == 7);
  CHECK(contours["contours"][1]["label"] == 300);
  const nlohmann::json stats = nlohmann::json::parse(read_text(folder / "s.json"));
  CHECK(stats["labels_in"] == 3);
  CHECK(stats["background_rule"] == "touching_groups");
  CHECK(stats["labels_out"] == 2);
  CHECK(cv::imread(folder / "ov.png", cv::IMREAD_UNCHANGED).type() == CV_8UC3);

  REQUIRE(folder.run("labels.png --labels --background-label 7 -o bg7.png --contours c.geojson -q").status == 0);
  const cv::Mat bg7 = cv::imread(folder / "bg7.png", cv::IMREAD_UNCHANGED);
  CHECK(cv::countNonZero(bg7 == 0) > 900);  // 0 is a label now, and the square of 7 is background
  const nlohmann::json geojson = nlohmann::json::parse(read_text(folder / "c.geojson"));
  for (const nlohmann::json& feature : geojson["features"]) CHECK(feature["properties"]["label"] != 7);

  // Without --labels the many-valued image is thresholded and smoothed as one mask, 8-bit 0/255.
  REQUIRE(folder.run("labels.png -o mask.png" + kFast).status == 0);
  CHECK(cv::imread(folder / "mask.png", cv::IMREAD_UNCHANGED).type() == CV_8UC1);

  check_one_error_line(folder.run("labels.png -o x.png --background-label 3"), "--background-label");

  // --background-rule picks the library's rule: the stats name it, and the labels are those smooth_labels gives
  // with it, byte for byte, on two squares with a zigzag shared edge (where Complement opens background at the
  // edge's ends and the other rules do not).
  cv::Mat zigzag(80, 100, CV_16UC1, cv::Scalar(0));
  zigzag(cv::Rect(16, 16, 66, 48)).setTo(2);
  zigzag(cv::Rect(16, 16, 32, 48)).setTo(1);
  for (int r = 16; r < 64; r += 2) zigzag.at<unsigned short>(r, 48) = 1;
  REQUIRE(cv::imwrite(folder / "zigzag.png", zigzag));
  const std::tuple<std::string, curvesmooth::BackgroundRule, std::string> rules[] = {
      {"touching-groups", curvesmooth::BackgroundRule::TouchingGroups, "touching_groups"},
      {"own", curvesmooth::BackgroundRule::OwnLevelSet, "own_level_set"},
      {"complement", curvesmooth::BackgroundRule::Complement, "complement"}};
  std::vector<cv::Mat> outputs;
  for (const auto& [name, rule, stats_name] : rules) {
    INFO("--background-rule " << name);
    REQUIRE(folder.run("zigzag.png --labels --background-rule " + name + " -o rule.png --stats rule.json -q").status == 0);
    CHECK(nlohmann::json::parse(read_text(folder / "rule.json"))["background_rule"] == stats_name);
    curvesmooth::LabelOptions options;
    options.background_rule = rule;
    outputs.push_back(cv::imread(folder / "rule.png", cv::IMREAD_UNCHANGED));
    CHECK(cv::countNonZero(outputs.back() != curvesmooth::smooth_labels(zigzag, options).labels) == 0);
  }
  CHECK(cv::countNonZero(outputs[0] != outputs[2]) > 0);  // the flag reached the library
  check_one_error_line(folder.run("labels.png -o x.png --background-rule own"), "--background-rule");
  check_one_error_line(folder.run("labels.png --labels -o x.png --background-rule none"), "--background-rule");
  cv::Mat colour(8, 8, CV_8UC3, cv::Scalar(1, 2, 3));
  REQUIRE(cv::imwrite(folder / "colour.png", colour));
  const Run bad = folder.run("colour.png --labels -o x.png");
  CHECK(bad.status == 3);
  check_one_error_line(bad, "colour.png");
}

// CGAL's storage order used to depend on what the process had done before, so in a folder run the same
// image gave a different mask from the second file on (3 of 4 copies differed from a single run).
TEST_CASE("a folder run gives each file the same bytes as a run on that file alone", "[cli][determinism]") {
  Folder folder("determinism");
  fs::create_directories(folder / "in");
  for (const char* name : {"a.png", "b.png", "c.png"})
    fs::copy_file(fs::path(CURVESMOOTH_SAMPLES_DIR) / "noisy_shape.png", fs::path(folder / "in") / name);
  REQUIRE(folder.run("in -o out --contours contours -q --jobs 1").status == 0);
  REQUIRE(folder.run("in/c.png -o alone.png --contours alone.json -q").status == 0);
  const std::string mask = read_text(folder / "alone.png"), contours = read_text(folder / "alone.json");
  for (const char* name : {"a", "b", "c"}) {
    INFO(name);
    CHECK(read_text(fs::path(folder / "out") / (std::string(name) + ".png")) == mask);
    CHECK(read_text(fs::path(folder / "contours") / (std::string(name) + ".contours.json")) == contours);
  }
}

TEST_CASE("the --threads option gives the same bytes for every N", "[cli][determinism]") {
  Folder folder("threads");
  fs::copy_file(fs::path(CURVESMOOTH_SAMPLES_DIR) / "noisy_shape.png", folder / "in.png");
  std::vector<std::string> masks, contours;
  for (const char* threads : {"1", "2", "0"}) {
    INFO("--threads " << threads);
    const std::string name = std::string("t") + threads;
    REQUIRE(folder.run("in.png -o " + name + ".png --contours " + name + ".json -q --threads " + threads).status == 0);
    masks.push_back(read_text(folder / (name + ".png")));
    contours.push_back(read_text(folder / (name + ".json")));
  }
  CHECK(masks[0] == masks[1]);
  CHECK(masks[0] == masks[2]);
  CHECK(contours[0] == contours[1]);
  CHECK(contours[0] == contours[2]);
  const Run bad = folder.run("in.png -o bad.png --threads -1");
  CHECK(bad.status == 2);
}

// One thread cannot spend more CPU time than wall time. With --threads 1 the pixel stages, the meshing and the
// writers still ran on every core (the one-file team was --jobs; session 28). (That every core is used without
// the flags is not asked here: on a loaded machine a team's threads need not overlap.)
TEST_CASE("a run with --threads 1 or --jobs 1 stays on one thread, one file or a folder", "[cli][threads]") {
  if (std::thread::hardware_concurrency() < 2) {
    WARN("one core: nothing to tell apart");
    return;
  }
  Folder folder("one_thread");
  cv::Mat mask(1024, 1024, CV_8UC1, cv::Scalar(0));
  cv::RNG random(5);
  for (int k = 0; k < 40; ++k)
    cv::circle(mask, cv::Point(random.uniform(60, 964), random.uniform(60, 964)), random.uniform(8, 60), cv::Scalar(255),
               cv::FILLED);
  for (int k = 0; k < 3000; ++k) mask.at<unsigned char>(random.uniform(0, 1024), random.uniform(0, 1024)) ^= 255;
  REQUIRE(cv::imwrite(folder / "in.png", mask));
  fs::create_directories(folder / "masks");
  for (const char* name : {"a.png", "b.png"}) fs::copy_file(folder / "in.png", fs::path(folder / "masks") / name);
  // One file, and a folder of two on one worker (there the command line's own team and OpenCV's pool followed the
  // worker's share of the cores, not --threads; at this size their loops were too short for this check to see it).
  for (const std::string run : {"in.png -o out.png --threads 1", "in.png -o out.png --jobs 1",
                                "masks -o out --jobs 1 --threads 1"}) {
    const double cpu = cpu_seconds(RUSAGE_CHILDREN);
    const auto start = std::chrono::steady_clock::now();
    REQUIRE(folder.run(run + " --contours " + (run[0] == 'm' ? "out" : "out.geojson") + " -q").status == 0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double spent = cpu_seconds(RUSAGE_CHILDREN) - cpu;
    INFO("'" << run << "': cpu " << spent << " s, wall " << wall << " s");
    CHECK(spent <= wall + 0.02);
  }
}

// --- hostile input (issue 18) ---

TEST_CASE("a --jobs value beyond the machine's cores is clamped with one warning line", "[cli][reliability]") {
  Folder folder("jobs");
  cv::imwrite(folder / "in.png", disks_mask({24, 24}, {{12, 12, 7}}));
  const Run run = folder.run("in.png -o out.png --jobs 100000" + kFast);  // crashed in libgomp (SIGSEGV)
  CHECK(run.status == 0);
  INFO(run.err);
  REQUIRE(run.lines().size() == 1);
  CHECK(run.lines()[0].rfind("curvesmooth: warning: --jobs 100000: ", 0) == 0);
  CHECK(fs::exists(folder / "out.png"));
}

TEST_CASE("32-bit label ids are never clipped: TIFF keeps them, PNG is refused unless they fit 16 bits",
          "[cli][labels][reliability]") {
  Folder folder("labels32");
  const int ids[] = {std::numeric_limits<int>::min(), -5, -1, 7, 100000, std::numeric_limits<int>::max()};
  cv::Mat labels(40, 240, CV_32SC1, cv::Scalar(0));
  for (int k = 0; k < 6; ++k) labels(cv::Rect(40 * k + 8, 8, 24, 24)).setTo(ids[k]);
  REQUIRE(cv::imwrite(folder / "labels.tif", labels));
  REQUIRE(cv::imread(folder / "labels.tif", cv::IMREAD_UNCHANGED).type() == CV_32SC1);

  // PNG holds 16 bits: three of these ids used to become background and two merged, with exit 0.
  const Run png = folder.run("labels.tif --labels -o out.png -q");
  CHECK(png.status == 2);
  check_one_error_line(png, "labels need 32-bit output: use .tif");
  CHECK(!fs::exists(folder / "out.png"));

  REQUIRE(folder.run("labels.tif --labels -o out.tif -q").status == 0);
  const cv::Mat out = cv::imread(folder / "out.tif", cv::IMREAD_UNCHANGED);
  REQUIRE(out.type() == CV_32SC1);
  for (int id : ids) {
    INFO(id);
    CHECK(cv::countNonZero(out == id) > 400);  // a 24 px square at radius 4 keeps most of its 576 px
  }

  // Ids that fit 16 bits go into a 16-bit PNG unchanged.
  cv::Mat small(40, 80, CV_32SC1, cv::Scalar(0));
  small(cv::Rect(8, 8, 24, 24)).setTo(65535);
  small(cv::Rect(48, 8, 24, 24)).setTo(300);
  REQUIRE(cv::imwrite(folder / "small.tif", small));
  REQUIRE(folder.run("small.tif --labels -o small.png -q").status == 0);
  const cv::Mat small_out = cv::imread(folder / "small.png", cv::IMREAD_UNCHANGED);
  REQUIRE(small_out.type() == CV_16UC1);
  CHECK(cv::countNonZero(small_out == 65535) > 400);
  CHECK(cv::countNonZero(small_out == 300) > 400);
}

TEST_CASE("non-finite pixels are left out of the threshold, counted, and do not empty the mask",
          "[cli][threshold][reliability]") {
  Folder folder("nonfinite");
  const float specials[] = {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN()};
  for (const float special : specials) {
    INFO(special);
    cv::Mat image(64, 64, CV_32FC1, cv::Scalar(0.1));
    image(cv::Rect(16, 16, 32, 32)).setTo(0.9);
    cv::randn(image(cv::Rect(0, 0, 64, 8)), 0.1, 0.01);  // grey levels: Otsu decides, not the two-valued rule
    image.at<float>(3, 60) = special;
    image.at<float>(30, 30) = special;  // inside the square: background, as a pinhole
    REQUIRE(cv::imwrite(folder / "float.tif", image));
    const Run run = folder.run("float.tif -o out.png --stats s.json" + kFast);
    REQUIRE(run.status == 0);
    REQUIRE(run.lines().size() == 1);
    CHECK(run.lines()[0].find("warning: float.tif: 2 non-finite pixels") != std::string::npos);
    const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
    CHECK(std::abs(cv::countNonZero(out) - 32 * 32) < 80);  // one +inf used to leave 0 foreground pixels
    const nlohmann::json stats = nlohmann::json::parse(read_text(folder / "s.json"));
    CHECK(stats["non_finite_pixels"] == 2);
    CHECK(stats["foreground_pixels_in"] == 32 * 32 - 1);
  }
}

TEST_CASE("unwritable outputs are found before the input is read, and a symlink loop is named as one",
          "[cli][status][reliability]") {
  Folder folder("outputs");
  std::ofstream(folder / "corrupt.png") << "not an image";
  fs::create_directories(folder / "taken");
  // Before, the stats folder was found only after the smoothing (exit 4 after the work); a corrupt
  // input shows the order: had the input been read first, the status would be 3.
  const Run stats = folder.run("corrupt.png -o out.png --stats taken");
  CHECK(stats.status == 4);
  check_one_error_line(stats, "--stats taken: cannot write: is a folder");

  fs::create_symlink("loop.png", folder.path() / "loop.png");
  const Run input = folder.run("loop.png -o out.png");
  CHECK(input.status == 3);
  check_one_error_line(input, "loop.png: cannot read: Too many levels of symbolic links");
  const Run output = folder.run("corrupt.png -o loop.png");
  CHECK(output.status == 4);
  check_one_error_line(output, "loop.png: cannot write: Too many levels of symbolic links");
  CHECK(folder.files() == std::vector<std::string>{"corrupt.png", "loop.png", "taken"});
}

TEST_CASE("an input over the pixel budget exits 3 naming its size and --max-pixels, before decoding",
          "[cli][status][reliability]") {
  Folder folder("budget");
  cv::imwrite(folder / "in.png", disks_mask({20, 10}, {{10, 5, 4}}));
  const Run small = folder.run("in.png -o out.png --max-pixels 199");
  CHECK(small.status == 3);
  check_one_error_line(small, "in.png: 20 x 10 pixels is over the pixel budget of 199 (raise it with --max-pixels)");
  CHECK(folder.run("in.png -o out.png --max-pixels 200" + kFast).status == 0);
  CHECK(folder.run("in.png -o out.png --max-pixels 0").status == 2);
  // A PNG header that claims 30000 x 30000 (a 874 KB file of zeros decoded to 11.2 GB, issue 18) is
  // refused from the header alone, at the default budget.
  std::string bomb = "\x89PNG\r\n\x1a\n";
  bomb += std::string("\0\0\0\x0dIHDR", 8);
  bomb += std::string("\0\0\x75\x30\0\0\x75\x30\x08\0\0\0\0", 13);  // 30000 = 0x7530, 8-bit grey
  bomb += std::string(4, '\0');                                        // CRC (not checked before decoding)
  std::ofstream(folder / "bomb.png", std::ios::binary) << bomb;
  const Run big = folder.run("bomb.png -o out2.png");
  CHECK(big.status == 3);
  check_one_error_line(big, "bomb.png: 30000 x 30000 pixels is over the pixel budget");
  CHECK(!fs::exists(folder / "out2.png"));
}

// --- no silent surprises (issue 17, section 4) ---

TEST_CASE("options that do not apply in the chosen mode exit 2 naming the option and the mode", "[cli][status][surprises]") {
  Folder folder("modes");
  cv::imwrite(folder / "in.png", disks_mask({20, 20}, {{10, 10, 5}}));
  struct Case {
    const char* arguments;
    const char* names;
  };
  const Case cases[] = {
      {"in.png --progress --labels -o out.png", "--progress applies to a single file in binary mode"},
      {"in.png -o out.png --overlay-on in.png", "--overlay-on needs --overlay"},
      {"in.png --labels -o out.png --invert", "--invert does not apply in label mode"},
      {"in.png --labels -o out.png --threshold 5", "--threshold does not apply in label mode"},
      {"in.png --labels -o out.png --blur 1", "--blur does not apply in label mode"},
      {"in.png -o out.png --contours-format svg", "--contours-format applies in folder mode only"},
      {"in.png -o out.png --glob '*.png'", "--glob applies in folder mode only"},
      {"in.png -o out.png --recursive", "--recursive applies in folder mode only"},
      {"in.png -o out.png --precision 18", "--precision"},
      {"in.png", "nothing to write"},
  };
  for (const Case& c : cases) {
    INFO(c.arguments);
    const Run run = folder.run(c.arguments);
    CHECK(run.status == 2);
    check_one_error_line(run, c.names);
  }
  CHECK(folder.files() == std::vector<std::string>{"in.png"});
}

TEST_CASE("a label image without --labels, and clamped values, each print one warning line", "[cli][surprises]") {
  Folder folder("warnings");
  cv::Mat labels(48, 96, CV_16UC1, cv::Scalar(0));
  labels(cv::Rect(8, 8, 24, 30)).setTo(3);
  labels(cv::Rect(32, 8, 24, 30)).setTo(9);
  labels(cv::Rect(60, 8, 24, 30)).setTo(400);
  REQUIRE(cv::imwrite(folder / "labels.png", labels));
  const Run run = folder.run("labels.png -o out.png" + kFast);
  CHECK(run.status == 0);
  REQUIRE(run.lines().size() == 1);
  CHECK(run.lines()[0] == "curvesmooth: warning: labels.png: looks like a label image: 4 distinct values; use --labels");
  CHECK(folder.run("labels.png -o out.png --threshold 0" + kFast).err.empty());  // asked for: no warning
  CHECK(folder.run("labels.png --labels -o out.png -q").err.empty());
  // The same ids in 8 bits (counted by a histogram, not a sort): the same count.
  cv::Mat small_ids;
  labels.convertTo(small_ids, CV_8U);  // 0, 3, 9 and 400 saturated to 255
  REQUIRE(cv::imwrite(folder / "ids8.png", small_ids));
  const Run eight_bit = folder.run("ids8.png -o out8.png" + kFast);
  REQUIRE(eight_bit.lines().size() == 1);
  CHECK(eight_bit.lines()[0] == "curvesmooth: warning: ids8.png: looks like a label image: 4 distinct values; use --labels");

  // A grey image with noise is not flat: no warning.
  cv::Mat grey(48, 64, CV_8UC1);
  cv::randu(grey, 0, 60);
  cv::circle(grey, {32, 24}, 14, cv::Scalar(200), cv::FILLED);
  REQUIRE(cv::imwrite(folder / "grey.png", grey));
  CHECK(folder.run("grey.png -o out.png" + kFast).err.empty());

  // --polish 10 runs as 6 (1.5 x radius 4) and --data-sigma 3 as 1 (radius / 4): said, and in the stats.
  cv::imwrite(folder / "disk.png", disks_mask({64, 64}, {{32, 32, 20}}));
  const Run clamped = folder.run("disk.png -o out.png --stats s.json --radius 4 --polish 10 --data-sigma 3 -q");
  CHECK(clamped.status == 0);
  INFO(clamped.err);
  REQUIRE(clamped.lines().size() == 2);
  CHECK(clamped.lines()[0] == "curvesmooth: warning: disk.png: --polish 10: used 6 px (scaled with images above 512 px, at most 1.5 x the radius)");
  CHECK(clamped.lines()[1] == "curvesmooth: warning: disk.png: --data-sigma 3: used 1 px (at most a quarter of the radius)");
  const nlohmann::json stats = nlohmann::json::parse(read_text(folder / "s.json"));
  CHECK(stats["polish_px"] == 6.0);
  CHECK(stats["polish_px_requested"] == 10.0);
  CHECK(stats["data_sigma_px"] == 1.0);
  CHECK(stats["data_sigma_px_requested"] == 3.0);
  CHECK(folder.run("disk.png -o out.png --radius 4 --polish 5 --data-sigma 0.5 -q").err.empty());  // within the caps
}

TEST_CASE("several --contours from one solve, without -o, with coordinates at --precision", "[cli][contours]") {
  Folder folder("contours");
  cv::imwrite(folder / "in.png", disks_mask({40, 30}, {{20, 15, 9}}));
  const Run run = folder.run("in.png --contours a.json --contours b.svg --contours c.geojson" + kFast);
  CHECK(run.status == 0);
  CHECK(folder.files() == std::vector<std::string>{"a.json", "b.svg", "c.geojson", "in.png"});  // no mask
  REQUIRE(folder.run("in.png --contours single.json" + kFast).status == 0);
  CHECK(read_text(folder / "a.json") == read_text(folder / "single.json"));  // the same solve

  // Default precision 3: no coordinate has more than 3 decimals, in any format.
  const auto max_decimals = [](const std::string& text) {
    std::size_t most = 0;
    for (std::size_t k = 0; k < text.size(); ++k) {
      if (text[k] != '.' || k == 0 || !std::isdigit(static_cast<unsigned char>(text[k - 1]))) continue;
      std::size_t n = 0;
      while (k + 1 + n < text.size() && std::isdigit(static_cast<unsigned char>(text[k + 1 + n]))) ++n;
      most = std::max(most, n);
    }
    return most;
  };
  for (const char* name : {"a.json", "b.svg", "c.geojson"}) {
    INFO(name);
    CHECK(max_decimals(read_text(folder / name)) <= 3);
    CHECK(max_decimals(read_text(folder / name)) >= 2);
  }
  REQUIRE(folder.run("in.png --contours exact.json --precision -1" + kFast).status == 0);
  CHECK(max_decimals(read_text(folder / "exact.json")) > 6);  // shortest round trip: about 15 digits
  REQUIRE(folder.run("in.png --contours one.json --precision 1" + kFast).status == 0);
  CHECK(max_decimals(read_text(folder / "one.json")) == 1);
  // Rounded or not, the rings describe the same mask.
  const auto mask_of = [&](const std::string& name) {
    return curvesmooth::rasterize(contours_of(nlohmann::json::parse(read_text(folder / name))), {40, 30});
  };
  CHECK(mismatches(mask_of("a.json"), mask_of("exact.json")) <= 1);
}

TEST_CASE("folder mode takes --glob and --recursive and lists what it skips", "[cli][folder]") {
  Folder folder("glob");
  fs::create_directories(folder / "in/sub");
  const cv::Mat disk = disks_mask({24, 24}, {{12, 12, 7}});
  for (const char* name : {"in/a_mask.png", "in/a_image.png", "in/sub/b_mask.png"}) cv::imwrite(folder / name, disk);
  std::ofstream(folder / "in/notes.txt") << "not an image";

  const Run plain = folder.run("in -o out" + std::string(kFast).substr(0, std::string(kFast).size() - 3));
  CHECK(plain.status == 0);
  CHECK(folder.files("out") == std::vector<std::string>{"a_image.png", "a_mask.png"});
  CHECK(plain.err.find("curvesmooth: skipped in/notes.txt (not an image name)") != std::string::npos);
  CHECK(plain.err.find("curvesmooth: skipped in/sub/ (a folder; --recursive takes it)") != std::string::npos);

  const Run glob = folder.run("in -o globbed --glob '*_mask.png' --recursive" + kFast);
  CHECK(glob.status == 0);
  CHECK(folder.files("globbed") == std::vector<std::string>{"a_mask.png", "sub"});
  CHECK(folder.files("globbed/sub") == std::vector<std::string>{"b_mask.png"});
  CHECK(folder.run("in -o none --glob '*.tif'").status == 3);  // nothing matches
}

TEST_CASE("the --help text has examples and no issue numbers", "[cli]") {
  Folder folder("helptext");
  const Run help = folder.run("--help");
  CHECK(help.status == 0);
  const std::string& text = help.out;
  CHECK(text.find("Examples:") != std::string::npos);
  CHECK(text.find("--max-pixels") != std::string::npos);
  CHECK(text.find("(issue") == std::string::npos);
}

namespace {

// The pixels of a COCO annotation's segmentation: RLE counts decoded (column-major, background first), or
// polygons rasterized at pixel centres (even-odd), as pycocotools reads them.
cv::Mat coco_pixels(const nlohmann::json& segmentation, cv::Size size) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  if (segmentation.is_object()) {
    long long at = 0;
    bool foreground = false;
    for (const nlohmann::json& count : segmentation["counts"]) {
      for (long long k = 0; k < count.get<long long>(); ++k, ++at)
        if (foreground) mask.at<unsigned char>(static_cast<int>(at % size.height), static_cast<int>(at / size.height)) = 255;
      foreground = !foreground;
    }
    return mask;
  }
  std::vector<curvesmooth::Contour> rings;
  for (const nlohmann::json& polygon : segmentation) {
    curvesmooth::Contour ring;
    for (std::size_t k = 0; k + 1 < polygon.size(); k += 2)
      ring.points.push_back({polygon[k].get<double>(), polygon[k + 1].get<double>()});
    rings.push_back(std::move(ring));
  }
  return curvesmooth::rasterize(rings, size);
}

}  // namespace

TEST_CASE("COCO output (--coco) writes one annotation per component whose pixels are the mask's, one file for a folder",
          "[cli][coco]") {
  Folder folder("coco");
  // A disk, and a ring (a disk with a hole): polygons for the first, RLE for the second.
  cv::Mat mask = disks_mask({64, 40}, {{16, 20, 10}, {46, 20, 13}});
  cv::circle(mask, {46, 20}, 6, cv::Scalar(0), cv::FILLED);
  cv::imwrite(folder / "in.png", mask);
  REQUIRE(folder.run("in.png --coco in.coco.json -o out.png" + kFast).status == 0);
  const nlohmann::json coco = nlohmann::json::parse(read_text(folder / "in.coco.json"));
  REQUIRE(coco["images"].size() == 1);
  CHECK(coco["images"][0]["file_name"] == "in.png");
  CHECK(coco["images"][0]["width"] == 64);
  REQUIRE(coco["annotations"].size() == 2);
  const cv::Mat out = cv::imread(folder / "out.png", cv::IMREAD_UNCHANGED);
  cv::Mat covered(out.size(), CV_8UC1, cv::Scalar(0));
  int rle = 0;
  for (const nlohmann::json& annotation : coco["annotations"]) {
    const cv::Mat pixels = coco_pixels(annotation["segmentation"], out.size());
    rle += annotation["segmentation"].is_object();
    CHECK(annotation["area"] == cv::countNonZero(pixels));
    CHECK(cv::countNonZero(pixels & covered) == 0);  // no pixel in two annotations
    covered |= pixels;
  }
  CHECK(rle == 1);  // the ring with its hole
  CHECK(mismatches(covered, out) == 0);

  // Folder mode: one dataset, images in sorted order, annotation ids 1..N, each image's annotations as the
  // single-file run gives them.
  fs::create_directories(folder.path() / "masks");
  cv::imwrite(folder / "masks/a.png", mask);
  cv::imwrite(folder / "masks/b.png", disks_mask({30, 30}, {{15, 15, 8}}));
  REQUIRE(folder.run("masks --coco dataset.json --jobs 2" + kFast).status == 0);
  const nlohmann::json dataset = nlohmann::json::parse(read_text(folder / "dataset.json"));
  REQUIRE(dataset["images"].size() == 2);
  CHECK(dataset["images"][0]["file_name"] == "a.png");
  CHECK(dataset["images"][1]["id"] == 2);
  REQUIRE(dataset["annotations"].size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(dataset["annotations"][k]["id"] == k + 1);
  CHECK(dataset["annotations"][2]["image_id"] == 2);
  CHECK(dataset["annotations"][0]["segmentation"] == coco["annotations"][0]["segmentation"]);
}

TEST_CASE("labelme output (--labelme) writes shapes labelme opens next to the image", "[cli][labelme]") {
  Folder folder("labelme");
  fs::create_directories(folder.path() / "ann");
  cv::Mat mask = disks_mask({64, 40}, {{46, 20, 13}});
  cv::circle(mask, {46, 20}, 6, cv::Scalar(0), cv::FILLED);
  cv::imwrite(folder / "in.png", mask);
  REQUIRE(folder.run("in.png --labelme ann/in.json" + kFast).status == 0);
  const nlohmann::json labelme = nlohmann::json::parse(read_text(folder / "ann/in.json"));
  CHECK(labelme["imagePath"] == "../in.png");  // relative to the JSON file's folder, as labelme resolves it
  CHECK(labelme["imageWidth"] == 64);
  REQUIRE(labelme["shapes"].size() == 2);  // the outer ring and its hole, in one group
  CHECK(labelme["shapes"][0]["flags"]["hole"] == false);
  CHECK(labelme["shapes"][1]["flags"]["hole"] == true);
  CHECK(labelme["shapes"][1]["group_id"] == labelme["shapes"][0]["group_id"]);

  fs::create_directories(folder.path() / "masks");
  cv::imwrite(folder / "masks/a.png", mask);
  REQUIRE(folder.run("masks --labelme out" + kFast).status == 0);
  CHECK(folder.files("out") == std::vector<std::string>{"a.json"});
  CHECK(nlohmann::json::parse(read_text(folder / "out/a.json"))["imagePath"] == "../masks/a.png");
}

TEST_CASE("an overlay on another image (--overlay-on) is drawn on another image of the input's size, checked before the work",
          "[cli][overlay]") {
  Folder folder("overlay_on");
  cv::imwrite(folder / "in.png", disks_mask({40, 30}, {{20, 15, 9}}));
  cv::Mat photo(30, 40, CV_8UC3, cv::Scalar(20, 140, 60));
  cv::imwrite(folder / "photo.png", photo);
  REQUIRE(folder.run("in.png --overlay plain.png" + kFast).status == 0);
  REQUIRE(folder.run("in.png --overlay on.png --overlay-on photo.png" + kFast).status == 0);
  const cv::Mat plain = cv::imread(folder / "plain.png"), on = cv::imread(folder / "on.png");
  // A corner pixel far from every curve is the background image's, at the overlay's gain.
  CHECK(plain.at<cv::Vec3b>(0, 0) != on.at<cv::Vec3b>(0, 0));
  CHECK(on.at<cv::Vec3b>(0, 0)[1] > on.at<cv::Vec3b>(0, 0)[0]);  // the photo's green shows

  cv::imwrite(folder / "small.png", cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)));
  const Run wrong = folder.run("in.png --overlay bad.png -o bad_mask.png --overlay-on small.png" + kFast);
  CHECK(wrong.status == 3);
  check_one_error_line(wrong, "10 x 10");
  CHECK(!fs::exists(folder / "bad.png"));
  CHECK(!fs::exists(folder / "bad_mask.png"));
  const Run alone = folder.run("in.png -o x.png --overlay-on photo.png" + kFast);
  CHECK(alone.status == 2);
  check_one_error_line(alone, "--overlay-on needs --overlay");
}

TEST_CASE("progress lines per cycle with --progress, none when stderr is not a terminal", "[cli][progress]") {
  Folder folder("progress");
  cv::imwrite(folder / "in.png", disks_mask({60, 40}, {{20, 20, 9}, {42, 20, 7}}));
  const Run quiet = folder.run("in.png -o a.png");  // stderr is a file here: no cycle lines, the summary only
  CHECK(quiet.status == 0);
  CHECK(quiet.lines().size() == 1);
  const Run loud = folder.run("in.png -o b.png --progress");
  CHECK(loud.status == 0);
  const std::vector<std::string> lines = loud.lines();
  REQUIRE(lines.size() >= 2);
  CHECK(lines[0].find("in.png: cycle 1: ") != std::string::npos);
  CHECK(lines[0].find(" vertices, ") != std::string::npos);
  CHECK(lines.back().find("contours") != std::string::npos);  // the summary stays last
  CHECK(read_text(folder / "a.png") == read_text(folder / "b.png"));
  CHECK(folder.run("in.png -o c.png --progress -q").status == 2);
}

TEST_CASE("label mode with --simplify: fewer points, one MultiPolygon per label, shared edges still shared",
          "[cli][labels][simplify]") {
  Folder folder("labels_simplify");
  cv::Mat labels(60, 80, CV_16UC1, cv::Scalar(0));
  for (int y = 6; y < 54; ++y)
    for (int x = 6; x < 74; ++x) labels.at<unsigned short>(y, x) = x + 0.5 < 40.0 + 6.0 * std::sin(y / 7.0) ? 1 : 2;
  cv::imwrite(folder / "labels.png", labels);
  REQUIRE(folder.run("labels.png --labels --contours full.geojson -q").status == 0);
  REQUIRE(folder.run("labels.png --labels --contours simple.geojson --simplify 0.3 -q").status == 0);
  const nlohmann::json full = nlohmann::json::parse(read_text(folder / "full.geojson"));
  const nlohmann::json simple = nlohmann::json::parse(read_text(folder / "simple.geojson"));
  REQUIRE(simple["features"].size() == 2);
  const auto points = [](const nlohmann::json& document, std::size_t feature) {
    std::set<std::pair<double, double>> out;
    for (const auto& polygon : document["features"][feature]["geometry"]["coordinates"])
      for (const auto& ring : polygon)
        for (const auto& p : ring) out.insert({p[0].get<double>(), p[1].get<double>()});
    return out;
  };
  CHECK(points(simple, 0).size() < points(full, 0).size() / 2);
  // The shared line's points (x between 30 and 50, away from the top and bottom) are the same in both labels.
  const auto one = points(simple, 0), two = points(simple, 1);
  int shared = 0, missing = 0;
  for (const auto& p : one)
    if (p.first > 30 && p.first < 50 && p.second > 10 && p.second < 50) ++shared, missing += two.count(p) == 0;
  CHECK(shared >= 4);
  CHECK(missing == 0);
}

namespace {

// A minimal GeoTIFF written byte by byte (little-endian, one uncompressed 8-bit strip), independent of the
// libtiff code under test: pixel scale 10 m, the corner of pixel (0, 0) at (500000, 6000000), EPSG 32633.
std::string handmade_geotiff(const cv::Mat& mask) {
  std::string out;
  const auto u16 = [&](unsigned v) { out += static_cast<char>(v & 255), out += static_cast<char>(v >> 8 & 255); };
  const auto u32 = [&](unsigned v) { u16(v & 65535), u16(v >> 16); };
  const auto f64 = [&](double v) {
    unsigned char b[8];
    std::memcpy(b, &v, 8);
    out.append(reinterpret_cast<char*>(b), 8);
  };
  const unsigned w = mask.cols, h = mask.rows, pixels = w * h;
  const std::vector<unsigned> keys = {1, 1, 0, 3, 1024, 0, 1, 1, 1025, 0, 1, 1, 3072, 0, 1, 32633};
  const unsigned entries = 12, ifd = 8, data = ifd + 2 + entries * 12 + 4;
  const unsigned scale_at = data, tie_at = scale_at + 24, keys_at = tie_at + 48, strip_at = keys_at + 2 * 16;
  out += "II";
  u16(42), u32(ifd);
  u16(entries);
  const auto entry = [&](unsigned tag, unsigned type, unsigned count, unsigned value) { u16(tag), u16(type), u32(count), u32(value); };
  entry(256, 4, 1, w), entry(257, 4, 1, h), entry(258, 3, 1, 8), entry(259, 3, 1, 1), entry(262, 3, 1, 1);
  entry(273, 4, 1, strip_at), entry(277, 3, 1, 1), entry(278, 4, 1, h), entry(279, 4, 1, pixels);
  entry(33550, 12, 3, scale_at), entry(33922, 12, 6, tie_at), entry(34735, 3, 16, keys_at);
  u32(0);
  f64(10), f64(10), f64(0);
  f64(0), f64(0), f64(0), f64(500000), f64(6000000), f64(0);
  for (unsigned k : keys) u16(k);
  for (int r = 0; r < mask.rows; ++r) out.append(reinterpret_cast<const char*>(mask.ptr(r)), w);
  return out;
}

// The DOUBLE values of a tag in a little-endian TIFF's first IFD (empty when absent).
std::vector<double> tiff_doubles(const std::string& file, unsigned tag) {
  const auto u16 = [&](std::size_t at) { return static_cast<unsigned>(static_cast<unsigned char>(file[at])) | static_cast<unsigned>(static_cast<unsigned char>(file[at + 1])) << 8; };
  const auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  if (file.size() < 8 || file.compare(0, 2, "II") != 0) return {};
  const std::size_t ifd = u32(4);
  for (unsigned k = 0, n = u16(ifd); k < n; ++k) {
    const std::size_t e = ifd + 2 + 12 * k;
    if (u16(e) != tag || u16(e + 2) != 12) continue;
    std::vector<double> values(u32(e + 4));
    std::memcpy(values.data(), file.data() + u32(e + 8), 8 * values.size());
    return values;
  }
  return {};
}

}  // namespace

TEST_CASE("a GeoTIFF keeps its place: --world GeoJSON in map coordinates with the CRS, and a georeferenced -o",
          "[cli][geotiff]") {
  Folder folder("geotiff");
  const cv::Mat mask = disks_mask({40, 30}, {{20, 15, 9}});
  {
    std::ofstream file(folder / "geo.tif", std::ios::binary);
    file << handmade_geotiff(mask);
  }
  REQUIRE(mismatches(cv::imread(folder / "geo.tif", cv::IMREAD_UNCHANGED), mask) == 0);  // the writer is sound
  const Run run = folder.run("geo.tif --world --contours world.geojson --contours pixels.json -o out.tif" + kFast);
  REQUIRE(run.status == 2);  // a JSON contour file has no map coordinates
  check_one_error_line(run, "--world needs GeoJSON contours");
  REQUIRE(folder.run("geo.tif --world --contours world.geojson -o out.tif" + kFast).status == 0);
  REQUIRE(folder.run("geo.tif --contours pixel.geojson" + kFast).status == 0);

  const nlohmann::json world = nlohmann::json::parse(read_text(folder / "world.geojson"));
  CHECK(world["crs"]["properties"]["name"] == "urn:ogc:def:crs:EPSG::32633");
  const nlohmann::json pixel = nlohmann::json::parse(read_text(folder / "pixel.geojson"));
  CHECK(!pixel.contains("crs"));
  const auto& w_ring = world["features"][0]["geometry"]["coordinates"][0];
  const auto& p_ring = pixel["features"][0]["geometry"]["coordinates"][0];
  REQUIRE(w_ring.size() == p_ring.size());
  double twice_area = 0.0;
  const std::size_t m = w_ring.size() - 1;  // closed rings; the map flips y, so the world ring runs backwards
  for (std::size_t k = 0; k < w_ring.size(); ++k) {
    // x = 500000 + 10 px, y = 6000000 - 10 py, to the 3 decimals of a pixel kept (a thousandth of 10 m)
    const auto& q = p_ring[(m - k % m) % m];
    CHECK(std::abs(w_ring[k][0].get<double>() - (500000 + 10 * q[0].get<double>())) <= 0.011);
    CHECK(std::abs(w_ring[k][1].get<double>() - (6000000 - 10 * q[1].get<double>())) <= 0.011);
    const auto& a = w_ring[k];
    const auto& b = w_ring[(k + 1) % w_ring.size()];
    twice_area += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
  }
  CHECK(twice_area > 0.0);  // RFC 7946: the exterior ring is counter-clockwise on the map (y up)

  const std::string out = read_text(folder / "out.tif");
  CHECK(tiff_doubles(out, 33550) == std::vector<double>{10, 10, 0});
  CHECK(tiff_doubles(out, 33922) == std::vector<double>{0, 0, 0, 500000, 6000000, 0});
  const cv::Mat smoothed = cv::imread(folder / "out.tif", cv::IMREAD_UNCHANGED);
  CHECK(smoothed.size() == mask.size());
  CHECK(mismatches(smoothed, mask) < 40);

  cv::imwrite(folder / "plain.png", mask);
  const Run plain = folder.run("plain.png --world --contours x.geojson" + kFast);
  CHECK(plain.status == 3);
  check_one_error_line(plain, "no georeference");
  CHECK(!fs::exists(folder / "x.geojson"));
}

TEST_CASE("the stats count components and holes in and out, and the summary says what went below the radius",
          "[cli][surprises]") {
  Folder folder("components");
  // Two disks well above the radius, two specks below it, and an annulus whose 1.5 px hole closes.
  cv::Mat mask = disks_mask({96, 64}, {{20, 20, 10}, {20, 46, 9}, {50, 14, 1.5}, {50, 50, 1.5}, {75, 32, 14}});
  cv::circle(mask, {75, 32}, 1, cv::Scalar(0), cv::FILLED);
  cv::imwrite(folder / "in.png", mask);
  const Run run = folder.run("in.png -o out.png --stats stats.json");
  REQUIRE(run.status == 0);
  const nlohmann::json stats = nlohmann::json::parse(read_text(folder / "stats.json"));
  CHECK(stats["components_in"] == 5);
  CHECK(stats["holes_in"] == 1);
  CHECK(stats["components_removed"] == 2);
  CHECK(stats["components_out"] == 3);
  CHECK(stats["holes_filled"] == 1);
  CHECK(stats["holes_out"] == 0);
  INFO(run.err);
  CHECK(run.err.find("2 of 5 components removed") != std::string::npos);
  CHECK(run.err.find("1 of 1 holes filled") != std::string::npos);
}

TEST_CASE("a thin long band is kept and counted by default, and removed with --no-keep-thin", "[cli][thin]") {
  Folder folder("thin");
  // A disk with a band 3 px wide and 70 px long: narrower than the radius 4 px, 23 widths long.
  cv::Mat mask(100, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {40, 50}, 25, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(64, 49, 70, 3)).setTo(255);
  cv::imwrite(folder / "in.png", mask);
  REQUIRE(folder.run("in.png -o kept.png --stats kept.json --radius 4 -q").status == 0);
  REQUIRE(folder.run("in.png -o cut.png --stats cut.json --radius 4 -q --no-keep-thin").status == 0);
  CHECK(nlohmann::json::parse(read_text(folder / "kept.json"))["thin_parts"] == 1);
  CHECK(nlohmann::json::parse(read_text(folder / "cut.json"))["thin_parts"] == 0);
  const cv::Mat kept = cv::imread(folder / "kept.png", cv::IMREAD_GRAYSCALE);
  const cv::Mat cut = cv::imread(folder / "cut.png", cv::IMREAD_GRAYSCALE);
  CHECK(cv::countNonZero(kept(cv::Rect(75, 50, 50, 1))) == 50);
  CHECK(cv::countNonZero(cut(cv::Rect(75, 50, 50, 1))) == 0);
}

TEST_CASE("a radius read from the mask (--radius auto) is reported with its estimate, and other words are refused",
          "[cli][noise]") {
  Folder folder("radius_auto");
  cv::Mat mask(100, 100, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {50, 50}, 30, cv::Scalar(255), cv::FILLED);
  cv::imwrite(folder / "in.png", mask);
  REQUIRE(folder.run("in.png -o out.png --radius auto --stats s.json -q").status == 0);
  const nlohmann::json stats = nlohmann::json::parse(read_text(folder / "s.json"));
  CHECK(stats["radius_auto"] == true);
  CHECK(stats["noise_boundary_px"].get<double>() < 0.1);  // a clean disk
  CHECK(stats["radius_px"].get<double>() == Approx(2.0));   // the estimate's floor
  // It is the default: the same bytes without --radius; --verbose names the radius and what it was read from.
  const Run plain = folder.run("in.png -o verbose.png --verbose");
  REQUIRE(plain.status == 0);
  CHECK(read_text(folder / "verbose.png") == read_text(folder / "out.png"));
  INFO(plain.err);
  CHECK(plain.err.find("radius 2.00 px (read from the mask: boundary wiggle 0.00 px, largest speck 0.00 px)") !=
        std::string::npos);
  CHECK(folder.run("in.png -o fixed.png --radius 4 --verbose").err.find("radius 4.00 px, ") != std::string::npos);
  const Run bad = folder.run("in.png -o bad.png --radius automatic");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--radius automatic") != std::string::npos);
  CHECK(!fs::exists(folder / "bad.png"));
}

TEST_CASE("the finest mesh size is automatic by default (min-size auto): 1 px up to R = 8 px, R / 8 above, and a "
          "number given is kept at any radius",
          "[cli][mesh]") {
  Folder folder("min_size_auto");
  cv::Mat mask(200, 200, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {100, 100}, 60, cv::Scalar(255), cv::FILLED);
  cv::imwrite(folder / "in.png", mask);
  int run = 0;
  const auto finest_px = [&](const std::string& arguments) {
    const std::string name = std::to_string(++run);
    REQUIRE(folder.run("in.png -o " + name + ".png --stats " + name + ".json -q " + arguments).status == 0);
    const nlohmann::json stats = nlohmann::json::parse(read_text(folder / (name + ".json")));
    return stats["cycles"][0]["min_size"].get<double>() / stats["pixel_size"].get<double>();
  };
  // The cycle's min_size is the smallest mean edge at a vertex: within a factor sqrt 2 of the finest size.
  CHECK(finest_px("--radius 16") > 1.5);
  CHECK(finest_px("--radius 16 --min-size auto") > 1.5);
  CHECK(finest_px("--radius 16 --min-size 1") < 1.5);
  CHECK(finest_px("--radius 4") < 1.5);
  const Run bad = folder.run("in.png -o bad.png --min-size big");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--min-size big") != std::string::npos);
}

TEST_CASE("the tunable that asks for huge pages is added once, after the user's own", "[cli][memory]") {
  using curvesmooth::cli::tunables_with_huge_pages;
  const std::string madvise = "always [madvise] never";
  CHECK(tunables_with_huge_pages(nullptr, madvise) == std::optional<std::string>("glibc.malloc.hugetlb=1"));
  CHECK(tunables_with_huge_pages("", madvise) == std::optional<std::string>("glibc.malloc.hugetlb=1"));
  CHECK(tunables_with_huge_pages("glibc.malloc.check=3", madvise) ==
        std::optional<std::string>("glibc.malloc.check=3:glibc.malloc.hugetlb=1"));
  CHECK(!tunables_with_huge_pages("glibc.malloc.hugetlb=1", madvise));  // the second start
  CHECK(!tunables_with_huge_pages("glibc.malloc.hugetlb=0", madvise));  // the user's choice
  CHECK(!tunables_with_huge_pages(nullptr, "[always] madvise never"));  // every heap has them already
  CHECK(!tunables_with_huge_pages(nullptr, "always madvise [never]"));
  CHECK(!tunables_with_huge_pages(nullptr, ""));  // no such file
}

TEST_CASE("the restart with huge pages changes no output", "[cli][memory]") {
  Folder folder("huge_pages");
  const std::string input = quote(kSamples + "/noisy_shape.png");
  REQUIRE(folder.run(input + " -o restarted.png --contours restarted.json --precision -1 -q").status == 0);
  // With the tunable set by the caller there is no restart (and with 0, no huge pages).
  const std::string command = "cd " + quote(folder.path().string()) + " && GLIBC_TUNABLES=glibc.malloc.hugetlb=0 " +
                              quote(kCli) + " " + input + " -o direct.png --contours direct.json --precision -1 -q";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(read_text(folder / "restarted.png") == read_text(folder / "direct.png"));
  CHECK(read_text(folder / "restarted.json") == read_text(folder / "direct.json"));
}
