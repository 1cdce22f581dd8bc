#include "results.hpp"

#include "arrays.hpp"
#include "pickling.hpp"

#include <curvesmooth/contours.hpp>
#include <curvesmooth/formats.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace py = pybind11;

namespace curvesmooth::python {

namespace {

// A ring's points are read in place as an (N, 2) float64 array: Point2 is exactly {double x, y}.
static_assert(sizeof(Point2) == 2 * sizeof(double) && offsetof(Point2, y) == sizeof(double));

/// One ring as Python sees it. `points` is a view into the owning result.
struct ContourRecord {
  py::array points;
  bool hole = false;
  int parent = -1;
  std::optional<int> label;  // label mode only
};

py::array points_view(const Ring& ring, const py::object& owner) {
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(ring.size()), 2};
  const std::vector<py::ssize_t> strides{sizeof(Point2), sizeof(double)};
  if (ring.empty()) return py::array_t<double>(shape, strides);
  return py::array_t<double>(shape, strides, &ring.front().x, owner);
}

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

CocoOptions coco_options(const std::string& file_name, int image_id, int category_id, const std::string& category_name,
                         int first_annotation_id, int precision) {
  return CocoOptions{file_name, image_id, category_id, category_name, first_annotation_id, precision};
}

// The keywords of to_coco(), defaults as CocoOptions{}.
template <class Class, class Function>
void def_to_coco(Class& cls, Function&& function, const char* doc) {
  const CocoOptions defaults;
  cls.def("to_coco", std::forward<Function>(function), py::kw_only(), py::arg("file_name") = defaults.file_name,
          py::arg("image_id") = defaults.image_id, py::arg("category_id") = defaults.category_id,
          py::arg("category_name") = defaults.category_name,
          py::arg("first_annotation_id") = defaults.first_annotation_id, py::arg("precision") = defaults.precision,
          doc);
}

}  // namespace

void bind_results(py::module_& module) {
  py::class_<ContourRecord>(module, "Contour",
                            "One smoothed boundary ring in pixel coordinates (x right, y down; pixel (col c, row r) "
                            "covers [c, c+1) x [r, r+1)).\n"
                            "points: (N, 2) float64 array of (x, y), the ring closed implicitly (the first point is "
                            "not repeated); outer rings have positive shoelace area, holes negative.\n"
                            "For napari or scikit-image (row, col) take points[:, ::-1] - 0.5.")
      .def_readonly("points", &ContourRecord::points)
      .def_readonly("hole", &ContourRecord::hole, "True when the ring bounds background enclosed by foreground")
      .def_readonly("parent", &ContourRecord::parent, "index of the innermost ring that encloses this one, -1 if none")
      .def_readonly("label", &ContourRecord::label, "the label this ring bounds (smooth_labels), else None")
      .def("__len__", [](const ContourRecord& c) { return c.points.shape(0); })
      .def("__repr__", [](const ContourRecord& c) {
        std::string text = "Contour(" + std::to_string(c.points.shape(0)) + " points, hole=" +
                           (c.hole ? "True" : "False") + ", parent=" + std::to_string(c.parent);
        if (c.label) text += ", label=" + std::to_string(*c.label);
        return text + ")";
      });

  py::class_<Result> result_class(module, "Result", "What smooth() returns: the mask, the contours and the report.");
  def_to_coco(
      result_class,
      [](const Result& r, const std::string& file_name, int image_id, int category_id, const std::string& category_name,
         int first_annotation_id, int precision) {
        return result_to_coco(r, coco_options(file_name, image_id, category_id, category_name, first_annotation_id,
                                              precision));
      },
      "COCO instance-segmentation JSON: one annotation per component (an outer ring with its holes); "
      "segmentation as polygons without holes, else uncompressed column-major RLE of the mask's pixels");
  result_class
      .def(py::pickle(&result_state, &result_from_state))
      .def_property_readonly(
          "mask", [](py::object self) { return array_view(self.cast<Result&>().mask, self); },
          "uint8 array of the input's shape, 255 = foreground, 0 = background (a view, no copy; mask > 0 for bool)")
      .def_property_readonly(
          "contours",
          [](py::object self) {
            py::list list;
            for (const Contour& c : self.cast<Result&>().contours)
              list.append(ContourRecord{points_view(c.points, self), c.hole, c.parent, std::nullopt});
            return list;
          },
          "list of Contour: the smoothed zero level set (outer rings and holes), pixel coordinates")
      .def_property_readonly(
          "report", [](const Result& r) { return json_loads(stats_to_json(r)); },
          "dict of the run, as the command line's --stats: energy, seconds, lambda, vertices, stop, cycles, ...")
      .def(
          "to_json",
          [](const Result& r, int precision) { return contours_to_json(r.contours, r.mask.cols, r.mask.rows, precision); },
          py::kw_only(), py::arg("precision") = -1,
          "the contours as the command line's .json; precision: decimals (-1 = exact; the command line's default is 3)")
      .def(
          "to_geojson", [](const Result& r, int precision) { return contours_to_geojson(r.contours, precision); },
          py::kw_only(), py::arg("precision") = -1, "the contours as GeoJSON (RFC 7946 orientation, pixel coordinates)")
      .def(
          "to_svg",
          [](const Result& r, int precision) { return contours_to_svg(r.contours, r.mask.cols, r.mask.rows, precision); },
          py::kw_only(), py::arg("precision") = -1, "the contours as an SVG document")
      .def(
          "to_labelme",
          [](const Result& r, const std::string& image_path, const std::string& label, int precision) {
            return result_to_labelme(r, LabelmeOptions{image_path, label, precision});
          },
          py::kw_only(), py::arg("image_path") = "", py::arg("label") = LabelmeOptions{}.label,
          py::arg("precision") = -1,
          "labelme JSON: one polygon shape per ring, holes with flags {'hole': True} in their component's group")
      .def("__repr__", [](const Result& r) {
        return "Result(mask " + std::to_string(r.mask.rows) + "x" + std::to_string(r.mask.cols) + ", " +
               std::to_string(r.contours.size()) + " contours)";
      });

  py::class_<LabelsOutput> labels_class(module, "LabelResult",
                                        "What smooth_labels() returns: the labels, the contours, the report.");
  def_to_coco(
      labels_class,
      [](const LabelsOutput& out, const std::string& file_name, int image_id, int category_id,
         const std::string& category_name, int first_annotation_id, int precision) {
        return labels_to_coco(out.result, coco_options(file_name, image_id, category_id, category_name,
                                                       first_annotation_id, precision));
      },
      "COCO JSON: one annotation per label (with 'label': id), polygons when the label has no hole, else RLE");
  labels_class
      .def(py::pickle(&labels_state, &labels_from_state))
      .def(
          "to_labelme",
          [](const LabelsOutput& out, const std::string& image_path, int precision) {
            LabelmeOptions options;
            options.image_path = image_path;
            options.precision = precision;
            return labels_to_labelme(out.result, options);
          },
          py::kw_only(), py::arg("image_path") = "", py::arg("precision") = -1,
          "labelme JSON: one polygon shape per ring, label and group_id the label id")
      .def_property_readonly(
          "labels",
          [](py::object self) {
            const LabelsOutput& out = self.cast<LabelsOutput&>();
            py::array view = array_view(out.result.labels, self);
            return out.dtype.is_none() ? view : py::array(view.attr("astype")(out.dtype));
          },
          "the smoothed label image, the input's shape and dtype (a view when the dtype is uint8, uint16 or int32)")
      .def_property_readonly(
          "contours",
          [](py::object self) {
            py::list list;
            for (const LabelContour& c : self.cast<LabelsOutput&>().result.contours)
              list.append(ContourRecord{points_view(c.contour.points, self), c.contour.hole, c.contour.parent, c.label});
            return list;
          },
          "list of Contour with .label: the boundaries of the output partition; neighbours share their edges")
      .def_property_readonly(
          "report", [](const LabelsOutput& out) { return json_loads(label_stats_to_json(out.result)); },
          "dict as the command line's --stats in label mode: one entry per input label")
      .def(
          "to_json",
          [](const LabelsOutput& out, int precision) { return label_contours_to_json(out.result, precision); },
          py::kw_only(), py::arg("precision") = -1, "the contours as the command line's .json in label mode")
      .def(
          "to_geojson",
          [](const LabelsOutput& out, int precision) { return label_contours_to_geojson(out.result, precision); },
          py::kw_only(), py::arg("precision") = -1, "the contours as GeoJSON with a 'label' property per feature")
      .def("__repr__", [](const LabelsOutput& out) {
        return "LabelResult(labels " + std::to_string(out.result.height) + "x" + std::to_string(out.result.width) + ", " +
               std::to_string(out.result.contours.size()) + " contours)";
      });
}

}  // namespace curvesmooth::python
