#pragma once
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>

namespace curvesmooth::cli {

/// The GLIBC_TUNABLES value that asks glibc's malloc for transparent huge pages, from the current value (null when
/// unset) and the kernel's mode line (/sys/kernel/mm/transparent_hugepage/enabled, as "always [madvise] never").
/// Nothing to do when the kernel gives huge pages to every heap ([always]) or to none ([never]), or when the
/// tunable is there already: set by the first start, or by the user (who may set it to 0).
inline std::optional<std::string> tunables_with_huge_pages(const char* current, const std::string& kernel_mode) {
  if (kernel_mode.find("[madvise]") == std::string::npos) return std::nullopt;
  if (current != nullptr && std::strstr(current, "glibc.malloc.hugetlb") != nullptr) return std::nullopt;
  const std::string setting = "glibc.malloc.hugetlb=1";
  return current != nullptr && *current != '\0' ? std::string(current) + ":" + setting : setting;
}

/// Starts the process again with huge pages for glibc's heap, which glibc reads only at start-up. A first touch of a
/// page costs about 8 us on the virtual machines measured, and a 2048 px job touches some 35 000 pages of 4 KB:
/// with 2 MB pages the scene at 2048 px ran in 1.78 s instead of 1.93 and the nucleus tile in 42.7 s instead of 46.2,
/// the same bytes (BENCHMARKS.md, "Speed, session 13"). A process-wide choice, so only the command line (and
/// bench_speed, which times the command line's work) makes it, never the library. Returns when there is nothing to
/// do or the start failed, with the environment as it was. Not under the sanitizers, whose malloc is their own.
inline void restart_with_huge_pages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  std::string kernel_mode;
  std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
  std::getline(mode_file, kernel_mode);
  const char* current = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> value = tunables_with_huge_pages(current, kernel_mode);
  if (!value) return;
  const std::optional<std::string> previous = current != nullptr ? std::optional<std::string>(current) : std::nullopt;
  if (setenv("GLIBC_TUNABLES", value->c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  if (previous)
    setenv("GLIBC_TUNABLES", previous->c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

}  // namespace curvesmooth::cli
