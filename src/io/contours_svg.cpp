#include <curvesmooth/contours.hpp>

#include "io/rounded_coordinate.hpp"

#include <charconv>
#include <string>
#include <vector>

namespace curvesmooth {

namespace {

// Shortest decimal form that reads back to the same double.
void append_number(std::string& out, double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.append(buffer, end);
}

void append_ring(std::string& out, const Ring& ring, int precision) {
  const Ring rounded = rounded_ring(ring, precision);
  for (std::size_t k = 0; k < rounded.size(); ++k) {
    out += k == 0 ? "M" : "L";
    append_number(out, rounded[k].x);
    out += ' ';
    append_number(out, rounded[k].y);
  }
  out += "Z";
}

}  // namespace

std::string contours_to_svg(const std::vector<Contour>& contours, int width, int height, int precision) {
  check_precision(precision);
  const std::string w = std::to_string(width), h = std::to_string(height);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " +
         h + "\">\n";
  out += "<g fill=\"black\" fill-rule=\"evenodd\" stroke=\"none\">\n";
  // One path per outer ring together with its holes, so each object stays one element.
  std::vector<std::vector<std::size_t>> holes(contours.size());
  for (std::size_t k = 0; k < contours.size(); ++k) {
    const int parent = contours[k].parent;
    if (contours[k].hole && parent >= 0 && parent < static_cast<int>(contours.size()) && !contours[parent].hole)
      holes[parent].push_back(k);
  }
  for (std::size_t k = 0; k < contours.size(); ++k) {
    const Contour& contour = contours[k];
    const int parent = contour.parent;
    const bool attached =
        contour.hole && parent >= 0 && parent < static_cast<int>(contours.size()) && !contours[parent].hole;
    if (attached || contour.points.empty()) continue;
    out += "<path d=\"";
    append_ring(out, contour.points, precision);
    for (std::size_t hole : holes[k])
      if (!contours[hole].points.empty()) append_ring(out, contours[hole].points, precision);
    out += "\"/>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace curvesmooth
