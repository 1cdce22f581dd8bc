#pragma once
// The command line's exit statuses, its one-line messages on stderr, and small text helpers.
#include <mutex>
#include <string>

namespace curvesmooth::cli {

// Exit statuses (documented in --help and the README; scripts rely on them).
constexpr int kOk = 0;
constexpr int kBadUsage = 2;
constexpr int kBadInput = 3;
constexpr int kFailed = 4;

/// A failure with its exit status; the message already names the file.
struct Failure {
  int status;
  std::string message;
};

/// One line at a time on stderr; held while a codec's own complaints are hidden (read_image.cpp).
extern std::mutex output_mutex;

void print_error(const std::string& message);    // "curvesmooth: error: ..."
void print_warning(const std::string& message);  // "curvesmooth: warning: ..."
void print_note(const std::string& message);     // "curvesmooth: ..."

std::string lower(std::string text);
std::string number(double value);  // as a user would write it (%g-like)

/// \throw Failure{kBadUsage, message} unless ok.
void require(bool ok, const std::string& message);

}  // namespace curvesmooth::cli
