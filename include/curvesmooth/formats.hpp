#pragma once
// Annotation formats of other tools: COCO instance segmentation and labelme (contours.hpp has our own).
#include <curvesmooth/labels.hpp>
#include <curvesmooth/smooth.hpp>

#include <string>

namespace curvesmooth {

/// What a COCO file says besides the objects: its one image and its one category.
struct CocoOptions {
  std::string file_name;                     // images[0].file_name, the image the annotations belong to
  int image_id = 1;
  int category_id = 1;
  std::string category_name = "foreground";  // label mode too: each label is one instance of this category
  int first_annotation_id = 1;               // annotations are numbered from here in output order
  int precision = -1;                        // polygon coordinates rounded to this many decimals; -1: exact
};

/// A smoothing as COCO instance-segmentation JSON (one line):
/// {"images": [{"id", "file_name", "width", "height"}], "categories": [{"id", "name", "supercategory"}],
///  "annotations": [{"id", "image_id", "category_id", "segmentation", "area", "bbox", "iscrowd": 0}, ...]}.
/// One annotation per component: an outer ring of result.contours with the holes whose parent it is (an
/// island in a hole is a component of its own), in contour order. Its pixels are those of result.mask
/// inside the outer ring and outside its holes (pixel centres, even-odd), so no pixel is in two
/// annotations (on the samples they cover the mask exactly). A component without pixels gets no annotation.
/// - segmentation: without holes, polygons [[x1, y1, x2, y2, ...]]: the outer ring as it is (the sub-pixel
///   curve, after any simplify()), pixel coordinates (geometry.hpp), implicitly closed (the first point not
///   repeated), at least 3 points. Its pixel centres are the object's pixels, except where smooth() cleared
///   a diagonal contact (smooth.hpp) or simplify() moved the ring, and, with a precision, where a centre lies
///   within the rounding (10^-precision px) of the ring, on either side of it. With holes (COCO polygons have none) or an
///   outer ring under 3 points: uncompressed RLE {"counts": [...], "size": [height, width]} of the object's
///   pixels in COCO's order: column-major, runs alternating background and foreground, starting with
///   background (a first count of 0 when pixel (0, 0) is foreground), summing to width * height.
/// - area: its number of pixels; bbox [x, y, w, h]: the box of its pixels, in pixels (integers).
/// \throw InvalidInput for a precision outside -1..17 or a result without its CV_8UC1 mask.
std::string result_to_coco(const Result& result, const CocoOptions& options = {});

/// A label smoothing as COCO JSON (as result_to_coco): one annotation per label present in result.labels,
/// in increasing label order, with "label": k added; its pixels are those equal to k. segmentation:
/// polygons of the label's outer rings when none of its rings is a hole (nor under 3 points), else RLE of
/// its pixels. The partition's rings rasterize to its labels (labels.hpp), so here polygons are exact.
std::string labels_to_coco(const LabelResult& result, const CocoOptions& options = {});

/// What a labelme file says besides the shapes.
struct LabelmeOptions {
  std::string image_path;            // "imagePath", the image file relative to the JSON file
  std::string label = "foreground";  // binary mode: every shape's label (label mode: the id as text)
  int precision = -1;                // coordinates rounded to this many decimals; -1: exact
};

/// A smoothing as labelme JSON (one line): {"version": "5.2.1", "flags": {}, "shapes": [...], "imagePath",
/// "imageData": null, "imageHeight", "imageWidth"}; one shape per ring of result.contours with at least
/// 3 points, in contour order: {"label", "points": [[x, y], ...], "group_id", "description": "",
/// "shape_type": "polygon", "flags": {"hole": b}}. labelme has no holes: a hole is a shape of its own with
/// flags.hole true, in its component's group (group_id: the outer rings numbered from 1 in contour
/// order, a hole taking its parent's). Points are pixel coordinates (geometry.hpp), which is how labelme
/// draws over the image. \throw InvalidInput for a precision outside -1..17.
std::string result_to_labelme(const Result& result, const LabelmeOptions& options = {});

/// A label smoothing as labelme JSON (as result_to_labelme): label = the id as text, group_id = the id.
std::string labels_to_labelme(const LabelResult& result, const LabelmeOptions& options = {});

}  // namespace curvesmooth
