#include "thread_scope.hpp"
#include "support/test_support.hpp"
#include "synthetic/corner_shapes.hpp"

#include <curvesmooth/labels.hpp>
#include <curvesmooth/smooth.hpp>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <functional>
#include <mutex>
#include <set>
#include <thread>

using namespace curvesmooth;

namespace {

struct Spent {
  double cpu = 0.0, wall = 0.0;
};

Spent spent_on(const std::function<void()>& work) {
  const double cpu = test::cpu_seconds(RUSAGE_SELF);
  const auto start = std::chrono::steady_clock::now();
  work();
  return {test::cpu_seconds(RUSAGE_SELF) - cpu, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

}  // namespace

TEST_CASE("ThreadScope bounds the calling thread's OpenMP team and gives the caller's back", "[threads]") {
  const int caller = omp_get_max_threads();
  omp_set_num_threads(3);
  {
    const ThreadScope one(1);
    CHECK(omp_get_max_threads() == 1);
    {
      const ThreadScope all(0);
      CHECK(omp_get_max_threads() == omp_get_num_procs());
    }
    CHECK(omp_get_max_threads() == 1);
  }
  CHECK(omp_get_max_threads() == 3);
  omp_set_num_threads(caller);
}

// One thread cannot spend more CPU time than wall time: a call that did (beyond the clocks' ticks) ran a team. Each
// call made the pixel stages' and the meshing's teams of every core when they took OpenMP's default (issue 15,
// session 28), with the default team at all cores as here. Only meaningful on a machine of two cores or more.
TEST_CASE("threads = 1 keeps every stage of smooth() and smooth_labels() on the calling thread", "[threads]") {
  if (omp_get_num_procs() < 2) {
    WARN("one core: nothing to tell apart");
    return;
  }
  const int caller = omp_get_max_threads();
  omp_set_num_threads(omp_get_num_procs());
  // No idle workers of an earlier team (another test's, when the tests share a process) may be spinning while the
  // calls below are timed: LLVM's runtime (the sanitizers' build) keeps them spinning 200 ms (KMP_BLOCKTIME), GCC's a
  // few milliseconds (GOMP_SPINCOUNT), and CPU time counts them. A soft pause lets them go.
  omp_pause_resource_all(omp_pause_soft);
  const synthetic::CornerShape shape = synthetic::noisy_circle(1024, 2.0);
  Options options;
  options.threads = 1;
  // smooth() reports its cycles on the calling thread, inside the call's scope: the team its loops get there.
  int team_in_call = 0;
  const auto record_team = [&](const CycleStats&) { team_in_call = omp_get_max_threads(); };
  options.on_cycle = record_team;
  const Spent smoothing = spent_on([&] { smooth(shape.mask, options); });
  INFO("smooth(): cpu " << smoothing.cpu << " s, wall " << smoothing.wall << " s");
  CHECK(smoothing.cpu <= smoothing.wall + 0.02);
  CHECK(team_in_call == 1);
  CHECK(omp_get_max_threads() == omp_get_num_procs());  // the caller's again

  // The calls with threads = 1 come before any team of more, for the same reason (measured: 9 ms of CPU beyond the
  // wall time after a two-thread smooth() with GCC's runtime, 0.2 ms with GOMP_SPINCOUNT=0; 0.07 to 0.19 s with
  // LLVM's under the address sanitizer, which failed session 29's CI).
  cv::Mat labels(512, 512, CV_16UC1, cv::Scalar(0));
  for (int k = 0; k < 64; ++k)
    cv::circle(labels, cv::Point(32 + 64 * (k % 8), 32 + 64 * (k / 8)), 20 + k % 7, cv::Scalar(k + 1), cv::FILLED);
  // The labels' solves report each cycle on the thread that ran it (Options::on_cycle): with threads = 1 all on the
  // caller's, with every core on more than one (their tasks are shared out dynamically).
  std::mutex guard;
  std::set<std::thread::id> reporters;
  const auto record_reporter = [&](const CycleStats&) {
    const std::lock_guard<std::mutex> lock(guard);
    reporters.insert(std::this_thread::get_id());
  };
  options.on_cycle = record_reporter;
  const Spent labelling = spent_on([&] { smooth_labels(labels, options); });
  INFO("smooth_labels(): cpu " << labelling.cpu << " s, wall " << labelling.wall << " s");
  CHECK(labelling.cpu <= labelling.wall + 0.02);
  CHECK(reporters == std::set<std::thread::id>{std::this_thread::get_id()});

  options.threads = 0;
  options.on_cycle = record_team;
  smooth(shape.mask, options);
  CHECK(team_in_call == omp_get_num_procs());
  options.on_cycle = record_reporter;
  reporters.clear();
  smooth_labels(labels, options);
  CHECK(reporters.size() > 1);
  omp_set_num_threads(caller);
}
