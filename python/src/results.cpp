#include "results.hpp"

#include "arrays.hpp"

#include <curvesmooth/export.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <optional>
#include <string>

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

  py::class_<Result>(module, "Result", "What smooth() returns: the mask, the contours and the report.")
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
      .def("to_json", [](const Result& r) { return contours_to_json(r.contours, r.mask.cols, r.mask.rows); },
           "the contours as the command line's .json")
      .def("to_geojson", [](const Result& r) { return contours_to_geojson(r.contours); },
           "the contours as GeoJSON (RFC 7946 orientation, pixel coordinates)")
      .def("to_svg", [](const Result& r) { return contours_to_svg(r.contours, r.mask.cols, r.mask.rows); },
           "the contours as an SVG document")
      .def("__repr__", [](const Result& r) {
        return "Result(mask " + std::to_string(r.mask.rows) + "x" + std::to_string(r.mask.cols) + ", " +
               std::to_string(r.contours.size()) + " contours)";
      });

  py::class_<LabelsOutput>(module, "LabelResult", "What smooth_labels() returns: the labels, the contours, the report.")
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
      .def("to_json", [](const LabelsOutput& out) { return label_contours_to_json(out.result); },
           "the contours as the command line's .json in label mode")
      .def("to_geojson", [](const LabelsOutput& out) { return label_contours_to_geojson(out.result); },
           "the contours as GeoJSON with a 'label' property per feature")
      .def("__repr__", [](const LabelsOutput& out) {
        return "LabelResult(labels " + std::to_string(out.result.height) + "x" + std::to_string(out.result.width) + ", " +
               std::to_string(out.result.contours.size()) + " contours)";
      });
}

}  // namespace curvesmooth::python
