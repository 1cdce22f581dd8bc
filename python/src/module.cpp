// The Python module curvesmooth._curvesmooth: smooth, smooth_labels, threshold_image and image files.
// Arrays are viewed, not copied, where their layout allows (arrays.hpp); the GIL is released while the
// library works, so Python threads smooth in parallel.
#include "arrays.hpp"
#include "errors.hpp"
#include "keywords.hpp"
#include "results.hpp"

#include <curvesmooth/errors.hpp>
#include <curvesmooth/contours.hpp>
#include <curvesmooth/labels.hpp>
#include <curvesmooth/simplify.hpp>
#include <curvesmooth/smooth.hpp>
#include <curvesmooth/threshold.hpp>

#include <opencv2/imgcodecs.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace curvesmooth;
using namespace curvesmooth::python;

namespace {

// A Mat that nothing else owns, as a numpy array that owns it.
py::array owned_array(cv::Mat mat) {
  auto* owned = new cv::Mat(std::move(mat));
  const py::capsule owner(owned, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return array_view(*owned, owner);
}

Result smooth_array(const py::array& mask, py::kwargs kwargs) {
  const Options options = options_from_keywords(kwargs);
  const double simplify_px = take_number(kwargs, "simplify", 0.0);
  reject_unknown_keywords(kwargs, "smooth");
  if (!std::isfinite(simplify_px) || simplify_px < 0.0)
    throw py::value_error("simplify must be a finite number >= 0, got " + py::str(py::float_(simplify_px)).cast<std::string>());
  py::object keep_alive;
  const cv::Mat input = mask_from_array(mask, keep_alive);
  py::gil_scoped_release release;
  Result result = smooth(input, options);
  if (simplify_px > 0.0) result.contours = simplify(result.contours, simplify_px);
  return result;
}

LabelsOutput smooth_label_array(const py::array& labels, py::kwargs kwargs) {
  const LabelOptions options = label_options_from_keywords(kwargs);
  reject_unknown_keywords(kwargs, "smooth_labels");
  py::object keep_alive;
  const cv::Mat input = labels_from_array(labels, keep_alive);
  LabelsOutput output;
  // Converted ids go back to the caller's dtype (int64 from skimage.measure.label, say).
  if (!py::reinterpret_borrow<py::object>(keep_alive.attr("dtype")).equal(labels.dtype())) output.dtype = labels.dtype();
  {
    py::gil_scoped_release release;
    output.result = smooth_labels(input, options);
  }
  return output;
}

ThresholdMethod threshold_method(const std::string& name) {
  if (name == "otsu") return ThresholdMethod::Otsu;
  if (name == "fixed") return ThresholdMethod::Fixed;
  if (name == "adaptive") return ThresholdMethod::Adaptive;
  throw py::value_error("method must be one of 'otsu', 'fixed', 'adaptive', got '" + name + "'");
}

py::array threshold_array(const py::array& image, const std::string& method, double value, int adaptive_block,
                          double adaptive_offset, bool invert, double blur) {
  ThresholdOptions options;
  options.method = threshold_method(method);
  options.value = value;
  options.adaptive_block_px = adaptive_block;
  options.adaptive_offset = adaptive_offset;
  options.invert = invert;
  options.blur_sigma_px = blur;
  py::object keep_alive;
  const cv::Mat input = image_from_array(image, keep_alive);
  cv::Mat mask;
  {
    py::gil_scoped_release release;
    mask = threshold_image(input, options);
  }
  return owned_array(std::move(mask));
}

py::array read_image_file(const std::string& path) {
  cv::Mat image;
  {
    py::gil_scoped_release release;
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  }
  if (image.empty()) throw IoError(path + ": cannot read it as an image (missing, unreadable or not an image)");
  return owned_array(std::move(image));
}

py::bytes encode_image(const py::array& image, const std::string& extension) {
  py::object keep_alive;
  const cv::Mat input = image_from_array(image, keep_alive);
  std::vector<unsigned char> bytes;
  bool ok = false;
  {
    py::gil_scoped_release release;
    ok = cv::imencode(extension, input, bytes);
  }
  if (!ok) throw InvalidInput("cannot encode a " + std::to_string(input.channels()) + "-channel image of dtype " +
                              dtype_name(image.dtype()) + " as " + extension);
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

void write_files(const std::map<std::string, py::bytes>& files) {
  std::vector<PendingFile> pending;
  for (const auto& [path, bytes] : files) pending.push_back({path, std::string(bytes)});
  py::gil_scoped_release release;
  write_files_atomically(pending);
}

}  // namespace

PYBIND11_MODULE(_curvesmooth, module) {
  module.doc() = "curvesmooth: smooths the boundaries of segmentation masks (the C++ library's binding).";
  module.attr("__version__") = CURVESMOOTH_VERSION;
  register_error_translation();
  bind_results(module);

  module.def("smooth", &smooth_array, py::arg("mask"),
             (std::string("smooth(mask, **keywords) -> Result\n\n"
                          "Smooths the boundaries of a binary mask: an (H, W) array, bool, any integer (non-zero = "
                          "foreground) or float (> 0.5 = foreground), in any memory order. bool, uint8 and uint16 "
                          "arrays whose rows are contiguous are read in place; hold them unchanged until it returns.\n\n"
                          "simplify=0.0      fewer contour vertices, at most this many pixels off (0 = none)\n") +
              smoothing_keywords_doc() +
              "Raises ValueError for a bad mask or option (the library's message), RuntimeError if the solver fails.")
                 .c_str());
  module.def("smooth_labels", &smooth_label_array, py::arg("labels"),
             (std::string("smooth_labels(labels, **keywords) -> LabelResult\n\n"
                          "Smooths every label of an (H, W) integer label image on its own and reassembles them as a "
                          "partition (every pixel gets exactly one label). Ids must fit in int32.\n\n"
                          "background_label=0           pixels of this value are background\n"
                          "background_rule='touching_groups'  or 'own_level_set' (the whole background smoothed; "
                          "slower) or 'complement' (cheaper; may open slivers)\n"
                          "margin_radii=3.0             a label's crop is its box grown by this many radii + 2 px\n") +
              smoothing_keywords_doc())
                 .c_str());
  const ThresholdOptions defaults;
  module.def("threshold_image", &threshold_array, py::arg("image"), py::kw_only(), py::arg("method") = "otsu",
             py::arg("value") = defaults.value, py::arg("adaptive_block") = defaults.adaptive_block_px,
             py::arg("adaptive_offset") = defaults.adaptive_offset, py::arg("invert") = defaults.invert,
             py::arg("blur") = defaults.blur_sigma_px,
             "Turns an image, (H, W) or (H, W, C) with C in 1..4 (BGR(A) as OpenCV), into a mask: uint8 (H, W), "
             "255 = foreground. A two-valued image is a mask as it is; otherwise method 'otsu', 'fixed' "
             "(foreground where intensity > value) or 'adaptive'; blur is a Gaussian pre-blur in pixels.");
  module.def("read_image", &read_image_file, py::arg("path"),
             "An image file as OpenCV reads it unchanged (8 or 16 bit, grey, BGR or BGRA), as a numpy array. "
             "Raises OSError when it cannot be read.");
  module.def("_encode_image", &encode_image, py::arg("image"), py::arg("extension") = ".png",
             "The bytes OpenCV writes for an image with this extension (the command line's encoder).");
  module.def("_write_files", &write_files, py::arg("files"),
             "Writes {path: bytes} atomically: all to temporary names, then renamed (write_files_atomically).");
}
