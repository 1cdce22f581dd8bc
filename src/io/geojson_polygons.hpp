#pragma once
#include <curvesmooth/contours.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace curvesmooth {

/// The GeoJSON Polygon coordinates of each outer contour that is still a polygon after rounding to `precision`
/// decimals (-1: as they are): its ring counter-clockwise, then those of its holes (contours whose parent it is)
/// clockwise, each ring closed; with the contour's index. What contours_to_geojson writes as one Feature each and a
/// label's MultiPolygon gathers.
std::vector<std::pair<std::size_t, nlohmann::ordered_json>> geojson_polygons(const std::vector<Contour>& contours,
                                                                             int precision);

/// Above this many polygons (or labels) the GeoJSON writers make their pieces on all threads.
constexpr std::size_t kManyPolygons = 64;

/// The FeatureCollection of features already written (each one's dump(); empty strings are left out): the document's
/// dump() with no indent, which writes a value the same wherever it stands, so the pieces can be written apart (and on
/// all threads).
std::string feature_collection(const std::vector<std::string>& features);

}  // namespace curvesmooth
