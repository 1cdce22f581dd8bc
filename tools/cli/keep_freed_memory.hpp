#pragma once
#include <malloc.h>

#include <limits>

namespace curvesmooth::cli {

/// Each adaptive pass frees and reallocates arrays of tens of megabytes. glibc serves those with mmap and gives
/// them back on free, so every pass paid the kernel to zero fresh pages again (page faults: 10 % of a 2048 px
/// job). Served from the heap and kept after free, they are reused (BENCHMARKS.md, "Allocation"). A
/// process-wide choice, so the command line makes it (and bench_speed's children, which time the command
/// line's work), never the library.
inline void keep_freed_memory() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

}  // namespace curvesmooth::cli
