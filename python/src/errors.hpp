#pragma once
// The library's exceptions as Python's: InvalidInput -> ValueError, IoError -> OSError, others -> RuntimeError.

namespace curvesmooth::python {

/// Registers the translation once, at import; the message is the library's own.
void register_error_translation();

}  // namespace curvesmooth::python
