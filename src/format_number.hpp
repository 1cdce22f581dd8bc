#pragma once
#include <sstream>
#include <string>

namespace curvesmooth {

/// A number as an error message shows it (shortest iostream form: 4, 0.5, 1e-06, nan, inf).
inline std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace curvesmooth
