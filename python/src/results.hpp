#pragma once
// The Python classes Contour, Result and LabelResult: views into the C++ results, not copies.
#include <curvesmooth/labels.hpp>
#include <curvesmooth/smooth.hpp>

#include <pybind11/pybind11.h>

namespace curvesmooth::python {

/// A smooth_labels() result and the dtype its labels go back to (None: the dtype the library returns).
struct LabelsOutput {
  LabelResult result;
  pybind11::object dtype = pybind11::none();
};

/// Defines Contour, Result and LabelResult in `module`.
void bind_results(pybind11::module_& module);

}  // namespace curvesmooth::python
