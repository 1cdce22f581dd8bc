#pragma once
#include <vector>

namespace curvesmooth {

/// A point in pixel coordinates: x right, y down; pixel (column c, row r) covers
/// [c, c+1) x [r, r+1) and its centre is (c + 0.5, r + 0.5), as in SVG.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// A closed ring of points; the closing edge from back() to front() is implied
/// (front() is not repeated at the end).
using Ring = std::vector<Point2>;

/// One boundary ring of a region.
/// Orientation (shoelace area in the coordinates as written): outer rings positive, holes negative,
/// so the foreground is always on the left when walking a ring with y pointing up (on the right on screen).
struct Contour {
  Ring points;
  bool hole = false;  // true when the ring bounds background enclosed by foreground
  int parent = -1;    // index of the innermost ring that encloses this one, -1 if none
};

/// Signed area by the shoelace formula (positive = counter-clockwise in x-right, y-up axes).
double signed_area(const Ring& ring);

}  // namespace curvesmooth
