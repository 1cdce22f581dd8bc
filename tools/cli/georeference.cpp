#include "georeference.hpp"

#include <nlohmann/json.hpp>
#include <tiffio.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>

namespace curvesmooth::cli {

namespace {

constexpr ttag_t kPixelScale = 33550, kTiepoint = 33922, kTransformation = 34264, kKeyDirectory = 34735,
                 kDoubleParams = 34736, kAsciiParams = 34737;
constexpr int kRasterTypeKey = 1025, kGeographicTypeKey = 2048, kProjectedTypeKey = 3072, kPixelIsPoint = 2;

// libtiff learns the GeoTIFF tags through a tag extender (as libgeotiff's xtiff does), so that it reads them
// without warnings and writes them.
TIFFExtendProc parent_extender = nullptr;
char kNames[6][24] = {"ModelPixelScaleTag", "ModelTiepointTag", "ModelTransformationTag",
                      "GeoKeyDirectoryTag", "GeoDoubleParamsTag", "GeoAsciiParamsTag"};
const TIFFFieldInfo kGeoFields[] = {
    {kPixelScale, -1, -1, TIFF_DOUBLE, FIELD_CUSTOM, 1, 1, kNames[0]},
    {kTiepoint, -1, -1, TIFF_DOUBLE, FIELD_CUSTOM, 1, 1, kNames[1]},
    {kTransformation, -1, -1, TIFF_DOUBLE, FIELD_CUSTOM, 1, 1, kNames[2]},
    {kKeyDirectory, -1, -1, TIFF_SHORT, FIELD_CUSTOM, 1, 1, kNames[3]},
    {kDoubleParams, -1, -1, TIFF_DOUBLE, FIELD_CUSTOM, 1, 1, kNames[4]},
    {kAsciiParams, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, kNames[5]},
};

void extend_with_geotiff(TIFF* tif) {
  TIFFMergeFieldInfo(tif, kGeoFields, sizeof(kGeoFields) / sizeof(kGeoFields[0]));
  if (parent_extender) parent_extender(tif);
}

void quiet_handler(const char*, const char*, va_list) {}  // our own one-line messages say what failed

void register_geotiff_tags() {
  static std::once_flag once;
  std::call_once(once, [] {
    parent_extender = TIFFSetTagExtender(extend_with_geotiff);
    TIFFSetWarningHandler(quiet_handler);
    TIFFSetErrorHandler(quiet_handler);
  });
}

// The values of an array tag registered with count TIFF_VARIABLE (-1), which libtiff passes as a uint16.
template <class T>
std::vector<T> array_tag(TIFF* tif, ttag_t tag) {
  uint16_t count = 0;
  T* data = nullptr;
  if (TIFFGetField(tif, tag, &count, &data) != 1 || data == nullptr) return {};
  return std::vector<T>(data, data + count);
}

// The value of a GeoKey stored in the directory itself (location 0), or -1.
int short_key(const std::vector<std::uint16_t>& directory, int key) {
  if (directory.size() < 4) return -1;
  const std::size_t keys = directory[3];
  for (std::size_t k = 0; k < keys && 4 + 4 * k + 3 < directory.size(); ++k) {
    const std::uint16_t* entry = &directory[4 + 4 * k];
    if (entry[0] == key && entry[1] == 0) return entry[3];
  }
  return -1;
}

}  // namespace

std::optional<Georeference> read_georeference(const std::string& path) {
  {
    std::ifstream in(path, std::ios::binary);
    char magic[2] = {0, 0};
    if (!in.read(magic, 2) || !((magic[0] == 'I' && magic[1] == 'I') || (magic[0] == 'M' && magic[1] == 'M')))
      return std::nullopt;
  }
  register_geotiff_tags();
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  if (!tif) return std::nullopt;
  Georeference g;
  g.pixel_scale = array_tag<double>(tif, kPixelScale);
  g.tiepoints = array_tag<double>(tif, kTiepoint);
  g.transformation = array_tag<double>(tif, kTransformation);
  g.key_directory = array_tag<std::uint16_t>(tif, kKeyDirectory);
  g.double_params = array_tag<double>(tif, kDoubleParams);
  char* ascii = nullptr;
  if (TIFFGetField(tif, kAsciiParams, &ascii) == 1 && ascii) g.ascii_params = ascii;
  TIFFClose(tif);

  const double shift = short_key(g.key_directory, kRasterTypeKey) == kPixelIsPoint ? -0.5 : 0.0;
  if (g.transformation.size() >= 16) {
    const std::vector<double>& m = g.transformation;  // row-major 4 x 4 on (col, row, 0, 1)
    g.affine[1] = m[0], g.affine[2] = m[1], g.affine[4] = m[4], g.affine[5] = m[5];
    g.affine[0] = m[3] + shift * (m[0] + m[1]);
    g.affine[3] = m[7] + shift * (m[4] + m[5]);
  } else if (g.pixel_scale.size() >= 2 && g.tiepoints.size() >= 6) {
    const std::vector<double>& t = g.tiepoints;  // (I, J, K) -> (X, Y, Z)
    const double sx = g.pixel_scale[0], sy = g.pixel_scale[1];
    g.affine[1] = sx, g.affine[2] = 0.0, g.affine[4] = 0.0, g.affine[5] = -sy;
    g.affine[0] = t[3] - (t[0] - shift) * sx;
    g.affine[3] = t[4] + (t[1] - shift) * sy;
  } else {
    return std::nullopt;
  }
  for (double a : g.affine)
    if (!std::isfinite(a)) return std::nullopt;
  const int projected = short_key(g.key_directory, kProjectedTypeKey);
  const int geographic = short_key(g.key_directory, kGeographicTypeKey);
  const int code = projected > 0 ? projected : geographic;
  g.epsg = code > 0 && code != 32767 ? code : 0;  // 32767: user-defined
  return g;
}

Point2 world_point(const Georeference& g, Point2 p) {
  return {g.affine[0] + g.affine[1] * p.x + g.affine[2] * p.y, g.affine[3] + g.affine[4] * p.x + g.affine[5] * p.y};
}

std::vector<Contour> to_world(const std::vector<Contour>& contours, const Georeference& g) {
  std::vector<Contour> world = contours;
  for (Contour& contour : world)
    for (Point2& p : contour.points) p = world_point(g, p);
  return world;
}

int world_precision(const Georeference& g, int pixel_digits) {
  if (pixel_digits < 0) return -1;
  const double pixel = std::min(std::hypot(g.affine[1], g.affine[4]), std::hypot(g.affine[2], g.affine[5]));
  const int extra = pixel > 0.0 ? std::max(0, static_cast<int>(std::ceil(-std::log10(pixel)))) : 0;
  return std::min(17, pixel_digits + extra);
}

std::string with_crs(const std::string& geojson, const Georeference& g) {
  if (g.epsg == 0) return geojson;
  nlohmann::ordered_json document = nlohmann::ordered_json::parse(geojson);
  nlohmann::ordered_json out;
  out["type"] = document["type"];
  out["crs"] = {{"type", "name"}, {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + std::to_string(g.epsg)}}}};
  out["features"] = std::move(document["features"]);
  return out.dump() + "\n";
}

std::string encode_geotiff(const cv::Mat& image, const Georeference& g) {
  register_geotiff_tags();
  const int depth = image.depth();
  if (image.channels() != 1 || (depth != CV_8U && depth != CV_16U && depth != CV_32S))
    throw std::runtime_error("GeoTIFF output needs a single-channel 8-, 16- or 32-bit image");
  char name[] = "/tmp/curvesmooth-geotiff-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for the GeoTIFF");
  ::close(fd);
  TIFF* tif = TIFFOpen(name, "w");
  if (!tif) {
    std::remove(name);
    throw std::runtime_error("libtiff cannot write the GeoTIFF");
  }
  const uint16_t bits = depth == CV_8U ? 8 : depth == CV_16U ? 16 : 32;
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(image.cols));
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(image.rows));
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, static_cast<uint16_t>(1));
  TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, static_cast<uint16_t>(depth == CV_32S ? SAMPLEFORMAT_INT : SAMPLEFORMAT_UINT));
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, static_cast<uint16_t>(PHOTOMETRIC_MINISBLACK));
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, static_cast<uint16_t>(PLANARCONFIG_CONTIG));
  TIFFSetField(tif, TIFFTAG_COMPRESSION, static_cast<uint16_t>(COMPRESSION_ADOBE_DEFLATE));
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(tif, 0));
  const auto set_doubles = [&](ttag_t tag, const std::vector<double>& values) {
    if (!values.empty()) TIFFSetField(tif, tag, static_cast<uint16_t>(values.size()), values.data());
  };
  set_doubles(kPixelScale, g.pixel_scale);
  set_doubles(kTiepoint, g.tiepoints);
  set_doubles(kTransformation, g.transformation);
  set_doubles(kDoubleParams, g.double_params);
  if (!g.key_directory.empty())
    TIFFSetField(tif, kKeyDirectory, static_cast<uint16_t>(g.key_directory.size()), g.key_directory.data());
  if (!g.ascii_params.empty()) TIFFSetField(tif, kAsciiParams, g.ascii_params.c_str());
  bool ok = true;
  for (int r = 0; r < image.rows && ok; ++r)
    ok = TIFFWriteScanline(tif, const_cast<uchar*>(image.ptr(r)), static_cast<uint32_t>(r), 0) == 1;
  TIFFClose(tif);
  std::ifstream in(name, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(name);
  if (!ok || bytes.empty()) throw std::runtime_error("libtiff cannot write the GeoTIFF");
  return bytes;
}

}  // namespace curvesmooth::cli
