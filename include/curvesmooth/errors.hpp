#pragma once
#include <stdexcept>
#include <string>

namespace curvesmooth {

/// Base of every exception curvesmooth throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad arguments: empty or wrongly typed image, an option out of range, an open polyline.
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// The numerical solver failed (factorization failed, non-finite values).
class SolverError : public Error {
 public:
  using Error::Error;
};

}  // namespace curvesmooth
