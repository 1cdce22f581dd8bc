#include "baselines/potrace_trace.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace curvesmooth::baselines {

namespace {

void write_pbm(const cv::Mat& mask, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out << "P4\n" << mask.cols << ' ' << mask.rows << '\n';
  const int row_bytes = (mask.cols + 7) / 8;
  std::string row(static_cast<std::size_t>(row_bytes), '\0');
  for (int r = 0; r < mask.rows; ++r) {
    std::fill(row.begin(), row.end(), '\0');
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<std::uint8_t>(r, c) != 0) row[static_cast<std::size_t>(c / 8)] |= static_cast<char>(0x80 >> (c % 8));
    out.write(row.data(), row_bytes);
  }
  if (!out) throw std::runtime_error("potrace_trace: cannot write " + path);
}

std::string run(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("potrace_trace: cannot run " + command);
  std::string output;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  if (pclose(pipe) != 0) throw std::runtime_error("potrace_trace: failed: " + command);
  return output;
}

}  // namespace

bool potrace_available() { return std::system("potrace --version > /dev/null 2>&1") == 0; }

std::vector<Polyline> potrace_trace(const cv::Mat& mask, const PotraceSettings& settings, const std::string& work_dir) {
  const std::string pbm = work_dir + "/mask.pbm";
  write_pbm(mask, pbm);
  char options[160];
  // -u 100: coordinates to 0.01 px, so the rounding adds nothing to the distances measured.
  std::snprintf(options, sizeof options, "-b geojson -u 100 -t %d -a %g -O %g", settings.turdsize, settings.alphamax,
                settings.opttolerance);
  const nlohmann::json doc = nlohmann::json::parse(run("potrace " + std::string(options) + " -o - '" + pbm + "'"));
  std::vector<Polyline> rings;
  for (const auto& feature : doc.at("features")) {
    const auto& geometry = feature.at("geometry");
    // Polygon: [outer, holes...]; MultiPolygon (not written by potrace 1.16, read anyway): a list of those.
    auto add_polygon = [&](const nlohmann::json& polygon) {
      for (const auto& ring_json : polygon) {
        Polyline ring;
        for (const auto& p : ring_json) ring.push_back({p.at(0).get<double>(), mask.rows - p.at(1).get<double>()});
        if (ring.size() > 1 && ring.front().x == ring.back().x && ring.front().y == ring.back().y) ring.pop_back();
        if (ring.size() >= 3) rings.push_back(std::move(ring));
      }
    };
    if (geometry.at("type") == "Polygon") add_polygon(geometry.at("coordinates"));
    else if (geometry.at("type") == "MultiPolygon")
      for (const auto& polygon : geometry.at("coordinates")) add_polygon(polygon);
  }
  return rings;  // GeoJSON's y points up from the bottom edge: flipped above into image rows
}

}  // namespace curvesmooth::baselines
