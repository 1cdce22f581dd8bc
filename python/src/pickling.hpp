#pragma once
// Result and LabelResult as picklable state, so that Dask (or multiprocessing) can send them between processes.
#include "results.hpp"

#include <curvesmooth/smooth.hpp>

#include <pybind11/pybind11.h>

namespace curvesmooth::python {

/// Everything in a Result, as plain Python values (arrays, tuples, numbers).
pybind11::tuple result_state(const Result& result);
/// \throw pybind11::value_error for a state that result_state did not make.
Result result_from_state(const pybind11::tuple& state);

pybind11::tuple labels_state(const LabelsOutput& output);
LabelsOutput labels_from_state(const pybind11::tuple& state);

}  // namespace curvesmooth::python
