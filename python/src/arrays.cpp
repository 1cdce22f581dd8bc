#include "arrays.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace py = pybind11;

namespace curvesmooth::python {

namespace {

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

py::module_ numpy() { return py::module_::import("numpy"); }

// OpenCV's depth for a native dtype it stores, or -1.
int cv_depth(const py::dtype& dtype) {
  if (!dtype.attr("isnative").cast<bool>()) return -1;
  const char kind = dtype.kind();
  const auto size = dtype.itemsize();
  if (kind == 'u' && size == 1) return CV_8U;
  if (kind == 'i' && size == 1) return CV_8S;
  if (kind == 'u' && size == 2) return CV_16U;
  if (kind == 'i' && size == 2) return CV_16S;
  if (kind == 'i' && size == 4) return CV_32S;
  if (kind == 'f' && size == 4) return CV_32F;
  if (kind == 'f' && size == 8) return CV_64F;
  return -1;
}

// cv::Mat has a row step but no column stride: an array whose rows are runs of contiguous pixels is
// viewed as it is (C order, crops, row steps); anything else (F order, transposes, column steps, negative
// strides, unaligned data) is copied once into C order.
py::array rows_contiguous(const py::array& array) {
  const auto item = array.itemsize();
  const py::ssize_t channels = array.ndim() == 3 ? array.shape(2) : 1;
  bool ok = array.attr("flags").attr("aligned").cast<bool>() && array.strides(1) == channels * item &&
            array.strides(0) >= array.shape(1) * channels * item;
  if (array.ndim() == 3) ok = ok && array.strides(2) == item;
  if (ok || array.size() == 0) return array;
  return numpy().attr("ascontiguousarray")(array);
}

cv::Mat header(const py::array& array, int depth) {
  const int rows = static_cast<int>(array.shape(0)), cols = static_cast<int>(array.shape(1));
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  if (array.size() == 0) return cv::Mat();
  // const_cast: the library only reads its inputs.
  return cv::Mat(rows, cols, CV_MAKETYPE(depth, channels), const_cast<void*>(array.data()),
                 static_cast<std::size_t>(array.strides(0)));
}

void check_size(const py::array& array, const char* what) {
  const py::ssize_t limit = std::numeric_limits<int>::max();
  if (array.shape(0) > limit || array.shape(1) > limit)
    throw py::value_error(std::string(what) + " is too large for OpenCV, shape " + shape_text(array));
}

}  // namespace

std::string dtype_name(const py::dtype& dtype) { return dtype.attr("name").cast<std::string>(); }

cv::Mat mask_from_array(const py::array& input, py::object& keep_alive) {
  if (input.ndim() != 2) throw py::value_error("mask must be a 2-D array (H, W), got shape " + shape_text(input));
  check_size(input, "mask");
  py::array array = input;
  const py::dtype dtype = array.dtype();
  const char kind = dtype.kind();
  const py::object uint8 = numpy().attr("uint8");
  if (kind == 'b') {
    array = array.attr("view")(uint8);  // numpy's bool is one byte, 0 or 1: non-zero = foreground as it is
  } else if (kind == 'u' && (cv_depth(dtype) == CV_8U || cv_depth(dtype) == CV_16U)) {
    // smooth() takes these as they are
  } else if (kind == 'i' || kind == 'u') {
    array = numpy().attr("not_equal")(array, 0).attr("view")(uint8);
  } else if (kind == 'f') {
    array = numpy().attr("greater")(array, 0.5).attr("view")(uint8);  // a probability map or a 0/1 float mask
  } else {
    throw py::value_error("mask dtype must be bool, integer or float, got " + dtype_name(dtype));
  }
  array = rows_contiguous(array);
  keep_alive = array;
  return header(array, cv_depth(array.dtype()));
}

cv::Mat labels_from_array(const py::array& input, py::object& keep_alive) {
  if (input.ndim() != 2)
    throw py::value_error("label image must be a 2-D array (H, W), got shape " + shape_text(input));
  check_size(input, "label image");
  py::array array = input;
  const py::dtype dtype = array.dtype();
  const char kind = dtype.kind();
  const int depth = cv_depth(dtype);
  if (kind == 'b') {
    array = array.attr("view")(numpy().attr("uint8"));
  } else if ((kind == 'u' && (depth == CV_8U || depth == CV_16U)) || (kind == 'i' && depth == CV_32S)) {
    // the library's own label types
  } else if (kind == 'i' || kind == 'u') {
    // skimage.measure.label and numpy's default give int64: fine as long as every id fits in int32
    if (array.size() > 0) {
      const py::object lo = array.attr("min")(), hi = array.attr("max")();
      if (lo < py::int_(std::numeric_limits<std::int32_t>::min()) || hi > py::int_(std::numeric_limits<std::int32_t>::max()))
        throw py::value_error("label ids must fit in a 32-bit signed integer, got " + py::str(lo).cast<std::string>() +
                              " to " + py::str(hi).cast<std::string>());
    }
    array = array.attr("astype")(numpy().attr("int32"));
  } else {
    throw py::value_error("label image dtype must be bool or integer, got " + dtype_name(dtype));
  }
  array = rows_contiguous(array);
  keep_alive = array;
  return header(array, cv_depth(array.dtype()));
}

cv::Mat image_from_array(const py::array& input, py::object& keep_alive) {
  const bool shape_ok = input.ndim() == 2 || (input.ndim() == 3 && input.shape(2) >= 1 && input.shape(2) <= 4);
  if (!shape_ok)
    throw py::value_error("image must be (H, W) or (H, W, C) with 1 to 4 channels, got shape " + shape_text(input));
  check_size(input, "image");
  py::array array = input;
  const py::dtype dtype = array.dtype();
  const char kind = dtype.kind();
  if (kind == 'b')
    array = array.attr("view")(numpy().attr("uint8"));
  else if (cv_depth(dtype) < 0 && (kind == 'i' || kind == 'u' || kind == 'f'))
    array = array.attr("astype")(numpy().attr("float64"));  // int64, uint32, float16, other byte orders
  else if (cv_depth(dtype) < 0)
    throw py::value_error("image dtype must be bool, integer or float, got " + dtype_name(dtype));
  array = rows_contiguous(array);
  keep_alive = array;
  return header(array, cv_depth(array.dtype()));
}

py::array array_view(const cv::Mat& mat, const py::object& owner) {
  py::dtype dtype;
  switch (mat.depth()) {
    case CV_8U: dtype = py::dtype::of<std::uint8_t>(); break;
    case CV_8S: dtype = py::dtype::of<std::int8_t>(); break;
    case CV_16U: dtype = py::dtype::of<std::uint16_t>(); break;
    case CV_16S: dtype = py::dtype::of<std::int16_t>(); break;
    case CV_32S: dtype = py::dtype::of<std::int32_t>(); break;
    case CV_32F: dtype = py::dtype::of<float>(); break;
    default: dtype = py::dtype::of<double>(); break;
  }
  std::vector<py::ssize_t> shape{mat.rows, mat.cols};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(mat.step[0]), static_cast<py::ssize_t>(mat.elemSize())};
  if (mat.channels() > 1) {
    shape.push_back(mat.channels());
    strides.push_back(static_cast<py::ssize_t>(mat.elemSize1()));
  }
  if (mat.empty()) return py::array(dtype, shape, strides);
  return py::array(dtype, shape, strides, mat.data, owner);
}

}  // namespace curvesmooth::python
