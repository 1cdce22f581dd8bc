#include "level_set/spin_then_sleep_barrier.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace curvesmooth;

TEST_CASE("the solver's barrier lets no thread into a phase before all have finished the one before",
          "[flow][threads]") {
  // Each phase, every thread adds one to the phase's counter; after the barrier, each must see all of the
  // team's additions and none of the next phase's. Some threads sleep first, so that the others reach the
  // sleeping branch of the wait, not only the spin.
  for (const int team : {1, 2, 3, 5}) {
    INFO("team of " << team);
    constexpr int kPhases = 200;
    SpinThenSleepBarrier barrier;
    barrier.reset(team);
    std::vector<std::atomic<int>> arrived(kPhases + 1);
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int member = 0; member < team; ++member)
      threads.emplace_back([&, member] {
        for (int phase = 0; phase < kPhases; ++phase) {
          if ((phase + member) % 17 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
          arrived[phase].fetch_add(1);
          barrier.wait();
          if (arrived[phase].load() != team || arrived[phase + 1].load() > team) wrong.fetch_add(1);
          barrier.wait();  // nobody adds to phase + 1 before everyone has checked phase
          if (arrived[phase + 1].load() != 0) wrong.fetch_add(1);
          barrier.wait();
        }
      });
    for (std::thread& thread : threads) thread.join();
    CHECK(wrong.load() == 0);
  }
}
