#include "pickling.hpp"

#include "arrays.hpp"

#include <pybind11/numpy.h>

#include <string>
#include <vector>

namespace py = pybind11;

namespace curvesmooth::python {

namespace {

// Every field of the report structs (smooth.hpp, labels.hpp): a field added there must be added here,
// or a pickled result comes back without it.
py::tuple cycle_state(const CycleStats& c) {
  return py::make_tuple(c.vertices, c.triangles, c.min_size, c.min_angle_deg, c.energy, c.steps, c.pseudo_time,
                        c.steady, c.gap, c.solve_seconds, c.remesh_seconds, c.zero_plateaus);
}

CycleStats cycle_from_state(const py::tuple& s) {
  CycleStats c;
  c.vertices = s[0].cast<int>();
  c.triangles = s[1].cast<int>();
  c.min_size = s[2].cast<double>();
  c.min_angle_deg = s[3].cast<double>();
  c.energy = s[4].cast<double>();
  c.steps = s[5].cast<long>();
  c.pseudo_time = s[6].cast<double>();
  c.steady = s[7].cast<bool>();
  c.gap = s[8].cast<double>();
  c.solve_seconds = s[9].cast<double>();
  c.remesh_seconds = s[10].cast<double>();
  c.zero_plateaus = s[11].cast<int>();
  return c;
}

py::tuple report_state(const SmoothReport& r) {
  py::list cycles;
  for (const CycleStats& c : r.cycles) cycles.append(cycle_state(c));
  return py::make_tuple(static_cast<int>(r.stop), r.lambda, r.energy, r.seconds, r.vertices, cycles, r.polish_px,
                        r.polish_guard_points, r.polish_seconds, r.data_sigma_px, r.vertex_budget, r.thin_parts,
                        r.radius_auto, r.noise_boundary_px, r.noise_speck_px, r.radius_px, r.specks_cleared);
}

SmoothReport report_from_state(const py::tuple& s) {
  SmoothReport r;
  r.stop = static_cast<StopReason>(s[0].cast<int>());
  r.lambda = s[1].cast<double>();
  r.energy = s[2].cast<double>();
  r.seconds = s[3].cast<double>();
  r.vertices = s[4].cast<int>();
  for (const py::handle c : s[5].cast<py::list>()) r.cycles.push_back(cycle_from_state(c.cast<py::tuple>()));
  r.polish_px = s[6].cast<double>();
  r.polish_guard_points = s[7].cast<int>();
  r.polish_seconds = s[8].cast<double>();
  r.data_sigma_px = s[9].cast<double>();
  r.vertex_budget = s[10].cast<long>();
  r.thin_parts = s[11].cast<int>();
  r.radius_auto = s[12].cast<bool>();
  r.noise_boundary_px = s[13].cast<double>();
  r.noise_speck_px = s[14].cast<double>();
  r.radius_px = s[15].cast<double>();
  r.specks_cleared = s[16].cast<int>();
  return r;
}

// A ring as an (N, 2) float64 array (a copy: the state outlives nothing).
py::array_t<double> ring_state(const Ring& ring) {
  py::array_t<double> points({static_cast<py::ssize_t>(ring.size()), py::ssize_t{2}});
  auto view = points.mutable_unchecked<2>();
  for (std::size_t i = 0; i < ring.size(); ++i) view(i, 0) = ring[i].x, view(i, 1) = ring[i].y;
  return points;
}

Ring ring_from_state(const py::handle& state) {
  const auto points = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(state);
  if (!points || points.ndim() != 2 || points.shape(1) != 2) throw py::value_error("bad pickled ring");
  Ring ring(static_cast<std::size_t>(points.shape(0)));
  const auto view = points.unchecked<2>();
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = {view(i, 0), view(i, 1)};
  return ring;
}

py::array image_state(const cv::Mat& image) { return py::array(array_view(image, py::none())).attr("copy")(); }

cv::Mat image_from_state(const py::handle& state) {
  py::object keep_alive;
  return image_from_array(py::reinterpret_borrow<py::array>(state), keep_alive).clone();
}

void check_size(const py::tuple& state, std::size_t size, const char* what) {
  if (state.size() != size) throw py::value_error(std::string("bad pickled ") + what);
}

}  // namespace

py::tuple result_state(const Result& result) {
  py::list contours;
  for (const Contour& c : result.contours) contours.append(py::make_tuple(ring_state(c.points), c.hole, c.parent));
  return py::make_tuple(image_state(result.mask), contours, report_state(result.report));
}

Result result_from_state(const py::tuple& state) {
  check_size(state, 3, "Result");
  Result result;
  result.mask = image_from_state(state[0]);
  for (const py::handle c : state[1].cast<py::list>()) {
    const py::tuple t = c.cast<py::tuple>();
    result.contours.push_back(Contour{ring_from_state(t[0]), t[1].cast<bool>(), t[2].cast<int>()});
  }
  result.report = report_from_state(state[2].cast<py::tuple>());
  return result;
}

py::tuple labels_state(const LabelsOutput& output) {
  const LabelResult& r = output.result;
  py::list contours, per_label;
  for (const LabelContour& c : r.contours)
    contours.append(py::make_tuple(ring_state(c.contour.points), c.contour.hole, c.contour.parent, c.label));
  for (const LabelStats& s : r.per_label)
    per_label.append(py::make_tuple(s.label, s.input_pixels, s.output_pixels,
                                    py::make_tuple(s.crop.x, s.crop.y, s.crop.width, s.crop.height),
                                    report_state(s.report)));
  return py::make_tuple(image_state(r.labels), contours, per_label, r.width, r.height, r.background_label, r.lambda,
                        r.seconds, output.dtype, static_cast<int>(r.background_rule));
}

LabelsOutput labels_from_state(const py::tuple& state) {
  check_size(state, 10, "LabelResult");
  LabelsOutput output;
  LabelResult& r = output.result;
  r.labels = image_from_state(state[0]);
  for (const py::handle c : state[1].cast<py::list>()) {
    const py::tuple t = c.cast<py::tuple>();
    r.contours.push_back(LabelContour{Contour{ring_from_state(t[0]), t[1].cast<bool>(), t[2].cast<int>()}, t[3].cast<int>()});
  }
  for (const py::handle s : state[2].cast<py::list>()) {
    const py::tuple t = s.cast<py::tuple>();
    const py::tuple crop = t[3].cast<py::tuple>();
    r.per_label.push_back(LabelStats{t[0].cast<int>(), t[1].cast<int>(), t[2].cast<int>(),
                                     cv::Rect(crop[0].cast<int>(), crop[1].cast<int>(), crop[2].cast<int>(), crop[3].cast<int>()),
                                     report_from_state(t[4].cast<py::tuple>())});
  }
  r.width = state[3].cast<int>();
  r.height = state[4].cast<int>();
  r.background_label = state[5].cast<int>();
  r.lambda = state[6].cast<double>();
  r.seconds = state[7].cast<double>();
  output.dtype = state[8];
  const int rule = state[9].cast<int>();
  if (rule < 0 || rule > static_cast<int>(BackgroundRule::TouchingGroups))
    throw py::value_error("LabelResult state: unknown background rule " + std::to_string(rule));
  r.background_rule = static_cast<BackgroundRule>(rule);
  return output;
}

}  // namespace curvesmooth::python
