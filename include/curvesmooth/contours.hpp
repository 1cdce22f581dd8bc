#pragma once
// Contour files (JSON, SVG, GeoJSON), the stats JSON and atomic writes of output files.
#include <curvesmooth/geometry.hpp>
#include <curvesmooth/smooth.hpp>

#include <string>
#include <vector>

namespace curvesmooth {

/// File formats for contours. Coordinates are pixel coordinates (geometry.hpp) in all of them.
enum class ContourFormat {
  Json,     // {"width": W, "height": H, "contours": [{"points": [[x, y], ...], "hole": false, "parent": -1}, ...]}
  Svg,      // one evenodd-filled <path> per outer ring with its holes, viewBox = the image
  GeoJson,  // RFC 7946 FeatureCollection of Polygons: exterior counter-clockwise, holes clockwise, rings closed
};

/// The format a file name asks for by its extension: .json, .svg or .geojson (any case).
/// \throw InvalidInput for any other extension; the message names the file.
ContourFormat contour_format_for(const std::string& path);

/// Contours as JSON in the layout of ContourFormat::Json; points as stored (the closing point is
/// not repeated); numbers in the shortest form that reads back exactly, after rounding to `precision`
/// decimals (-1: not rounded; the same in every writer below).
/// \throw InvalidInput for a precision outside -1 to 17.
std::string contours_to_json(const std::vector<Contour>& contours, int width, int height, int precision = -1);

/// Contours as an SVG document of width x height user units (one per pixel, y down, as SVG).
std::string contours_to_svg(const std::vector<Contour>& contours, int width, int height, int precision = -1);

/// Contours as GeoJSON (RFC 7946): one Feature per outer ring, a Polygon whose first ring is the
/// outer ring and the others its holes (the rings whose parent it is). Orientation follows the sign
/// of the shoelace area of the coordinates as written: exterior rings positive (counter-clockwise),
/// holes negative (clockwise); each ring repeats its first point at the end. Coordinates are
/// pixel coordinates [x, y], not longitude and latitude. Rings with fewer than 3 points are left out.
std::string contours_to_geojson(const std::vector<Contour>& contours, int precision = -1);

/// One of the three above, as `format` says.
std::string format_contours(const std::vector<Contour>& contours, int width, int height, ContourFormat format,
                            int precision = -1);

/// Statistics of a smoothing as JSON: {"energy", "seconds", "lambda", "vertices", "stop", "width",
/// "height", "pixel_size", "radius_px", "contours", "cycles": [{"vertices", "triangles", "min_size",
/// "min_angle_deg", "energy", "steps", "pseudo_time", "steady", "solve_seconds", "remesh_seconds", "zero_plateaus"}, ...]}.
/// Energies, lambda and min_size are in normalized units (longer side = 1); radius_px = 2 / (lambda * p).
std::string stats_to_json(const Result& result);

/// A file to write: its final name and its full contents.
struct PendingFile {
  std::string path;
  std::string bytes;
};

/// Writes every file to a temporary name next to it (NAME.tmp, or NAME.N.tmp when that exists
/// already; an existing file is never touched), flushes it to disk, and only when all are written
/// renames each onto its name. On any failure the temporary files are removed, nothing else is
/// touched, and the error is thrown; so no file is ever left half-written.
/// \throw IoError naming the file and the system's reason.
void write_files_atomically(const std::vector<PendingFile>& files);

}  // namespace curvesmooth
