#pragma once
#include <exception>

namespace curvesmooth {

/// The first exception thrown by the iterations of a parallel loop, kept for the thread that started the loop: an
/// exception may not leave an OpenMP region (the runtime would terminate the process), so each iteration runs
/// through run() and the loop's owner calls rethrow() after the region.
class FirstException {
 public:
  template <class Body>
  void run(Body&& body) noexcept {
    try {
      body();
    } catch (...) {
#pragma omp critical(curvesmooth_first_exception)
      if (!error_) error_ = std::current_exception();
    }
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::exception_ptr error_;
};

}  // namespace curvesmooth
