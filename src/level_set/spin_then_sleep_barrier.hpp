#pragma once
// The barrier between the primal-dual solver's half-steps (issue 15).
#include <atomic>
#include <condition_variable>
#include <mutex>

namespace curvesmooth {

/// A reusable barrier for a fixed team that spins briefly and then sleeps. libgomp's barriers spin for a long
/// time before they sleep: on a loaded machine a spinning thread eats the time slice its descheduled partner
/// needs, and 2 threads ran 2x slower than 1 (BENCHMARKS.md, "Threads"). Sleeping after a short spin hands
/// the core over; on an idle machine the spin almost always ends the wait.
class SpinThenSleepBarrier {
 public:
  /// Sets the team size; call while no thread waits.
  void reset(int team) {
    team_ = team;
    arrived_.store(0, std::memory_order_relaxed);
  }

  /// Returns once all `team` threads have called it. Writes before it are visible to every thread after it.
  void wait() {
    if (team_ == 1) return;
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == team_) {
      arrived_.store(0, std::memory_order_relaxed);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        generation_.fetch_add(1, std::memory_order_acq_rel);
      }
      wake_.notify_all();
      return;
    }
    for (int spin = 0; spin < kSpins; ++spin)
      if (generation_.load(std::memory_order_acquire) != generation) return;
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != generation; });
  }

 private:
  static constexpr int kSpins = 20000;  // some microseconds: a half-step's imbalance, not a time slice
  int team_ = 1;
  std::atomic<int> arrived_{0};
  std::atomic<unsigned> generation_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace curvesmooth
