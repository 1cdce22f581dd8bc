#include "keywords.hpp"

#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace curvesmooth::python {

namespace {

template <class T>
T cast_keyword(const py::handle& value, const char* key, const char* type) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(key) + " must be " + type + ", got " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>());
  }
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

// float(value) for numbers only: Python's and numpy's ints and floats, not bools or strings.
double as_number(const py::handle& value, const char* key) {
  if (PyBool_Check(value.ptr()) || !PyNumber_Check(value.ptr()) || PyUnicode_Check(value.ptr()))
    throw py::type_error(std::string(key) + " must be a number, got " + type_name(value));
  PyObject* number = PyNumber_Float(value.ptr());
  if (number == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::float_>(number).cast<double>();
}

long as_integer(const py::handle& value, const char* key) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(std::string(key) + " must be an integer, got " + type_name(value));
  return cast_keyword<long>(value, key, "an integer");
}

// True or False (numpy's bool too): a flag given as 1 or "yes" is more likely a mistake than a wish.
bool as_bool(const py::handle& value, const char* key) {
  if (!PyBool_Check(value.ptr()) && type_name(value) != "bool_")
    throw py::type_error(std::string(key) + " must be True or False, got " + type_name(value));
  return py::bool_(py::reinterpret_borrow<py::object>(value));
}

template <class Enum>
Enum as_choice(const py::handle& value, const char* key, const std::vector<std::pair<const char*, Enum>>& choices) {
  const std::string text = cast_keyword<std::string>(value, key, "a string");
  std::string names;
  for (const auto& [name, choice] : choices) {
    if (text == name) return choice;
    names += std::string(names.empty() ? "" : ", ") + "'" + name + "'";
  }
  throw py::value_error(std::string(key) + " must be one of " + names + ", got '" + text + "'");
}

using Setter = std::function<void(Options&, const py::handle&)>;

// One row per keyword: the command line's flag name (lambda_ since lambda is reserved in Python).
const std::vector<std::pair<const char*, Setter>>& smoothing_keywords() {
  static const std::vector<std::pair<const char*, Setter>> table{
      {"radius",
       [](Options& o, const py::handle& v) {
         if (py::isinstance<py::str>(v) && v.cast<std::string>() == "auto")
           o.radius_auto = true;
         else
           o.radius_px = as_number(v, "radius");
       }},
      {"lambda_", [](Options& o, const py::handle& v) { o.lambda = as_number(v, "lambda_"); }},
      {"corners", [](Options& o, const py::handle& v) { o.corners = as_bool(v, "corners"); }},
      {"model",
       [](Options& o, const py::handle& v) {
         o.model = as_choice<Model>(v, "model", {{"polished", Model::Polished}, {"paper", Model::Paper}});
       }},
      {"polish", [](Options& o, const py::handle& v) { o.polish_px = as_number(v, "polish"); }},
      {"data_sigma", [](Options& o, const py::handle& v) { o.data_sigma_px = as_number(v, "data_sigma"); }},
      {"keep_thin", [](Options& o, const py::handle& v) { o.keep_thin = as_bool(v, "keep_thin"); }},
      {"mesh",
       [](Options& o, const py::handle& v) {
         o.mesh = as_choice<MeshMode>(v, "mesh", {{"adaptive", MeshMode::Adaptive}, {"uniform", MeshMode::Uniform}});
       }},
      {"h", [](Options& o, const py::handle& v) { o.h = as_number(v, "h"); }},
      {"h0", [](Options& o, const py::handle& v) { o.h0 = as_number(v, "h0"); }},
      {"min_size", [](Options& o, const py::handle& v) { o.min_size_px = as_number(v, "min_size"); }},
      {"scheme",
       [](Options& o, const py::handle& v) {
         o.scheme = as_choice<Scheme>(v, "scheme", {{"fast", Scheme::Fast}, {"paper", Scheme::Paper}});
       }},
      {"eps", [](Options& o, const py::handle& v) { o.eps = as_number(v, "eps"); }},
      {"paper_dt", [](Options& o, const py::handle& v) { o.paper_dt = as_number(v, "paper_dt"); }},
      {"reinit_every",
       [](Options& o, const py::handle& v) { o.reinit_every = static_cast<int>(as_integer(v, "reinit_every")); }},
      {"steady_window", [](Options& o, const py::handle& v) { o.steady_window = as_number(v, "steady_window"); }},
      {"steady_tol", [](Options& o, const py::handle& v) { o.steady_tol = as_number(v, "steady_tol"); }},
      {"gap_tol", [](Options& o, const py::handle& v) { o.gap_tol = as_number(v, "gap_tol"); }},
      {"max_steps", [](Options& o, const py::handle& v) { o.max_steps = as_integer(v, "max_steps"); }},
      {"band_factor", [](Options& o, const py::handle& v) { o.band_factor = as_number(v, "band_factor"); }},
      {"gradation", [](Options& o, const py::handle& v) { o.gradation = as_number(v, "gradation"); }},
      {"energy_rel_tol", [](Options& o, const py::handle& v) { o.energy_rel_tol = as_number(v, "energy_rel_tol"); }},
      {"threads", [](Options& o, const py::handle& v) { o.threads = static_cast<int>(as_integer(v, "threads")); }},
      {"max_vertices", [](Options& o, const py::handle& v) { o.max_vertices = as_integer(v, "max_vertices"); }},
      {"max_pixels", [](Options& o, const py::handle& v) { o.max_pixels = as_integer(v, "max_pixels"); }},
      {"max_cycles",
       [](Options& o, const py::handle& v) { o.max_cycles = static_cast<int>(as_integer(v, "max_cycles")); }},
  };
  return table;
}

}  // namespace

std::string smoothing_keywords_doc() {
  // The defaults are read from Options{}, so the help cannot drift from the library.
  const Options d;
  const auto number = [](double value) {
    std::ostringstream out;
    out << value;
    return out.str();
  };
  return "Smoothing keywords (the command line's flags; the defaults are the C++ Options'):\n"
         "    radius=" + (d.radius_px > 0.0 ? number(d.radius_px) : std::string("'auto'")) + "  blobs thinner than about this radius (pixels) vanish; lambda = 2 / (radius * pixel size); 'auto' reads it from the mask\n"
         "    lambda_=" + number(d.lambda) + "  the fidelity weight in normalized units (longer side = 1); > 0 overrides radius\n"
         "    corners=" + (d.corners ? "True" : "False") + "  keep corners (lambda raised towards detected corners)\n"
         "    model='" + (d.model == Model::Polished ? "polished" : "paper") + "'  'polished' (TV-L1, then the polish) or 'paper' (TV-L1 alone)\n"
         "    polish=" + number(d.polish_px) + "  the polish's Gaussian scale in pixels (0 = none)\n"
         "    data_sigma=" + number(d.data_sigma_px) + "  the fit is to the mask seen at this Gaussian scale in pixels (0 = the raw mask)\n"
         "    keep_thin=" + (d.keep_thin ? "True" : "False") + "  keep parts narrower than the radius that are at least 4 widths long\n"
         "    mesh='" + (d.mesh == MeshMode::Adaptive ? "adaptive" : "uniform") + "'  'adaptive' or 'uniform'\n"
         "    h=" + number(d.h) + ", h0=" + number(d.h0) + "  uniform mesh size (0 = one pixel); the adaptive loop's first size (normalized)\n"
         "    min_size=" + number(d.min_size_px) + "  the adaptive mesh's smallest edge near the curve, pixels (0 = automatic: 1 px, R / 8 above R = 8 px)\n"
         "    scheme='" + (d.scheme == Scheme::Fast ? "fast" : "paper") + "'  'fast' (primal-dual) or 'paper' (the paper's explicit scheme, slow)\n"
         "    eps, paper_dt, reinit_every, steady_window, steady_tol, gap_tol, max_steps, band_factor, gradation,\n"
         "    energy_rel_tol, max_cycles: the solver's and the adaptive loop's settings (include/curvesmooth/options.hpp)\n"
         "    threads=" + std::to_string(d.threads) + "  threads of the call, every stage (0 = all cores; the same bits for any value)\n"
         "    max_vertices=" + std::to_string(d.max_vertices) + "  the adaptive mesh's vertex budget (0 = automatic: the smaller of one per pixel + 100000 and 48 per min_size of boundary + 100000)\n"
         "    max_pixels=" + std::to_string(d.max_pixels) + "  larger images are refused (ValueError)\n";
}

Options options_from_keywords(py::dict& kwargs) {
  Options options;
  for (const auto& [key, set] : smoothing_keywords()) {
    if (!kwargs.contains(key)) continue;
    set(options, kwargs[key]);
    PyDict_DelItemString(kwargs.ptr(), key);
  }
  return options;
}

double take_number(py::dict& kwargs, const char* key, double fallback) {
  if (!kwargs.contains(key)) return fallback;
  const double value = as_number(kwargs[key], key);
  PyDict_DelItemString(kwargs.ptr(), key);
  return value;
}

LabelOptions label_options_from_keywords(py::dict& kwargs) {
  LabelOptions options;
  options.smoothing = options_from_keywords(kwargs);
  if (kwargs.contains("background_label")) {
    options.background_label = static_cast<int>(as_integer(kwargs["background_label"], "background_label"));
    PyDict_DelItemString(kwargs.ptr(), "background_label");
  }
  if (kwargs.contains("background_rule")) {
    options.background_rule = as_choice<BackgroundRule>(
        kwargs["background_rule"], "background_rule",
        {{"touching_groups", BackgroundRule::TouchingGroups}, {"own_level_set", BackgroundRule::OwnLevelSet},
         {"complement", BackgroundRule::Complement}});
    PyDict_DelItemString(kwargs.ptr(), "background_rule");
  }
  options.margin_radii = take_number(kwargs, "margin_radii", options.margin_radii);
  return options;
}

void reject_unknown_keywords(const py::dict& kwargs, const char* function) {
  for (const auto& item : kwargs)
    throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" +
                         py::str(item.first).cast<std::string>() + "'");
}

}  // namespace curvesmooth::python
