#pragma once
// GeoTIFF georeferencing (issue 17): read from an input TIFF, applied to contours (--world), and written
// back into a TIFF output, so a smoothed mask stays where its input was on the map.
#include <curvesmooth/geometry.hpp>

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace curvesmooth::cli {

/// The GeoTIFF tags of an image (raw, to copy), and the pixel-to-world map they define.
struct Georeference {
  std::vector<double> pixel_scale, tiepoints, transformation, double_params;  // tags 33550, 33922, 34264, 34736
  std::vector<std::uint16_t> key_directory;                                   // tag 34735
  std::string ascii_params;                                                   // tag 34737
  // World = affine(pixel): x = a[0] + a[1] c + a[2] r, y = a[3] + a[4] c + a[5] r, with (c, r) the pixel
  // coordinates of geometry.hpp (corner of pixel (0, 0) at (0, 0)); PixelIsPoint rasters are shifted by half
  // a pixel, since their tiepoints name pixel centres.
  double affine[6] = {0, 1, 0, 0, 0, 1};
  int epsg = 0;  // the projected or geographic CRS's EPSG code; 0 when user-defined or absent
};

/// The georeference of a TIFF file, or nothing when the file is not a TIFF or has no model tags (a
/// pixel scale with a tiepoint, or a model transformation).
std::optional<Georeference> read_georeference(const std::string& path);

/// A point in pixel coordinates mapped to world coordinates (the affine map above).
Point2 world_point(const Georeference& georeference, Point2 pixel);

/// Contours mapped to world coordinates. Hole flags and parents stay; orientation follows the map (a
/// north-up raster flips y), which the GeoJSON writer corrects to RFC 7946's rule.
std::vector<Contour> to_world(const std::vector<Contour>& contours, const Georeference& georeference);

/// Decimals for world coordinates that keep `pixel_digits` decimals of a pixel (-1: exact).
int world_precision(const Georeference& georeference, int pixel_digits);

/// A GeoJSON FeatureCollection with the CRS named as GDAL and QGIS read it ("crs": {"type": "name",
/// "properties": {"name": "urn:ogc:def:crs:EPSG::N"}}); unchanged when the EPSG code is unknown.
std::string with_crs(const std::string& geojson, const Georeference& georeference);

/// A single-channel 8-, 16- or 32-bit image as a lossless (Deflate) TIFF carrying the georeference's tags.
/// \throw std::runtime_error when libtiff fails.
std::string encode_geotiff(const cv::Mat& image, const Georeference& georeference);

}  // namespace curvesmooth::cli
