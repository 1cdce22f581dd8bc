#include "messages.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

namespace curvesmooth::cli {

std::mutex output_mutex;

void print_error(const std::string& message) {
  const std::lock_guard<std::mutex> lock(output_mutex);
  std::cerr << "curvesmooth: error: " << message << "\n";
}

void print_warning(const std::string& message) {
  const std::lock_guard<std::mutex> lock(output_mutex);
  std::cerr << "curvesmooth: warning: " << message << "\n";
}

void print_note(const std::string& message) {
  const std::lock_guard<std::mutex> lock(output_mutex);
  std::cerr << "curvesmooth: " << message << "\n";
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void require(bool ok, const std::string& message) {
  if (!ok) throw Failure{kBadUsage, message};
}

}  // namespace curvesmooth::cli
