#pragma once
// The threads one library call may use: Options::threads bounds every parallel loop of the call, not only the
// solver's.
#include <omp.h>

namespace curvesmooth {

/// Within its lifetime, the calling thread's OpenMP regions run on at most `threads` threads (0 = all cores); the
/// caller's setting comes back at the end. Without it the pixel stages, the meshing and the polish took OpenMP's
/// default team, every core: a pipeline calling smooth() from one thread per core with threads = 1, or a Dask
/// worker of one thread, had every call start a team of its own (BENCHMARKS.md, session 28).
class ThreadScope {
 public:
  explicit ThreadScope(int threads) : previous_(omp_get_max_threads()) {
    omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs());
  }
  ~ThreadScope() { omp_set_num_threads(previous_); }
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  int previous_;
};

}  // namespace curvesmooth
