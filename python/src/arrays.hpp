#pragma once
// numpy arrays <-> cv::Mat at the binding's boundary: views where the layout allows, one conversion where not.
#include <opencv2/core.hpp>
#include <pybind11/numpy.h>

#include <string>

namespace curvesmooth::python {

/// A binary mask for smooth(): bool, uint8 and uint16 arrays are viewed in place (non-zero = foreground);
/// other integer arrays become (a != 0) and float arrays (a > 0.5), as one uint8 array.
/// `keep_alive` receives the array the Mat points into; it must outlive the Mat.
/// \throw pybind11::value_error for a shape other than (H, W) or a dtype that is not bool, integer or float.
cv::Mat mask_from_array(const pybind11::array& array, pybind11::object& keep_alive);

/// A label image for smooth_labels(): uint8, uint16 and int32 viewed in place; bool and other integer
/// dtypes converted to int32 (or uint8 for bool) when every value fits.
/// \throw pybind11::value_error for a bad shape or dtype, or ids outside int32.
cv::Mat labels_from_array(const pybind11::array& array, pybind11::object& keep_alive);

/// An image for threshold_image(): (H, W) or (H, W, C) with C in 1..4, channels last (BGR(A) order as
/// OpenCV). uint8, int8, uint16, int16, int32, float32, float64 viewed in place; bool as uint8; other
/// integers converted to float64.
cv::Mat image_from_array(const pybind11::array& array, pybind11::object& keep_alive);

/// A numpy view of `mat` (no copy) whose base is `owner`, which must keep the Mat's data alive.
/// Shape (rows, cols) for one channel, (rows, cols, channels) otherwise.
pybind11::array array_view(const cv::Mat& mat, const pybind11::object& owner);

/// The dtype's name as numpy prints it ("int64"), for error messages.
std::string dtype_name(const pybind11::dtype& dtype);

}  // namespace curvesmooth::python
