#include "errors.hpp"

#include <curvesmooth/errors.hpp>

#include <opencv2/core.hpp>
#include <pybind11/pybind11.h>

#include <exception>

namespace curvesmooth::python {

void register_error_translation() {
  // Only the cases Python names differently; SolverError, Error and other std::exceptions fall through to
  // pybind11's own translation, which gives RuntimeError (std::bad_alloc: MemoryError) with the message.
  pybind11::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const cv::Exception& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace curvesmooth::python
