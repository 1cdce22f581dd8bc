// curvesmooth: the command line. One file or a folder of files in; smoothed masks, overlays,
// contours and statistics out. Every error is one line on stderr naming the file; outputs are
// written to temporary files and renamed, so no half-written file is ever left behind.
#include "coco_dataset.hpp"
#include "command_line.hpp"
#include "huge_pages.hpp"
#include "keep_freed_memory.hpp"
#include "messages.hpp"
#include "run_job.hpp"

#include <omp.h>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <new>
#include <sstream>
#include <thread>

namespace curvesmooth::cli {
namespace {

int run(int argc, char** argv) {
  const CommandLine command = parse_command_line(argc, argv);
  if (command.exit_status >= 0) return command.exit_status;
  const Settings& settings = command.settings;
  const std::vector<Job>& jobs = command.jobs;
  const int cores = command.cores;
  if (!command.folder_mode) {
    // One file: --threads N, else --jobs N (all cores by default), is every loop's team, the library's, OpenCV's
    // and the writers' (the team was --jobs alone, so --threads 1 still ran the pixel stages on every core).
    Settings file_settings = settings;
    if (!settings.threads_given) file_settings.options.threads = settings.jobs;
    omp_set_num_threads(file_settings.options.threads);
    cv::setNumThreads(file_settings.options.threads);
    const Outcome outcome = run_job(jobs.front(), file_settings);
    if (outcome.status != kOk) {
      print_error(outcome.message);
      return outcome.status;
    }
    if (!settings.quiet) print_note(outcome.message);
    return kOk;
  }

  // Folder mode: a pool of workers takes files in order; each file's library call runs on one
  // thread when the pool is as large as the machine, so the two levels do not oversubscribe it.
  const auto start = std::chrono::steady_clock::now();
  const int workers = std::min<int>(settings.jobs, static_cast<int>(jobs.size()));
  const int threads_per_file = std::max(1, cores / workers);
  Settings file_settings = settings;
  if (!settings.threads_given) file_settings.options.threads = threads_per_file;
  // OpenCV's pool is the process's: one thread when the workers share the machine, else the file's threads.
  cv::setNumThreads(workers > 1 ? 1 : file_settings.options.threads);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::vector<Outcome> outcomes(jobs.size());
  const auto work = [&] {
    omp_set_num_threads(file_settings.options.threads);  // the file's threads, --threads when given
    for (std::size_t k = next++; k < jobs.size(); k = next++) {
      outcomes[k] = run_job(jobs[k], file_settings);
      const std::size_t finished = ++done;
      const std::string counter = "[" + std::to_string(finished) + "/" + std::to_string(jobs.size()) + "] ";
      if (outcomes[k].status != kOk)
        print_error(outcomes[k].message);
      else if (!settings.quiet)
        print_note(counter + outcomes[k].message);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();

  int status = kOk;
  if (!command.coco.empty()) {  // one COCO file of every input that succeeded
    std::vector<std::string> parts;
    for (const Outcome& outcome : outcomes) parts.push_back(outcome.coco);
    try {
      curvesmooth::write_files_atomically({{command.coco, merge_coco(parts)}});
    } catch (const curvesmooth::IoError& e) {
      print_error(e.what());
      status = kFailed;
    }
  }
  std::string failed;
  std::size_t failures = 0;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    if (outcomes[k].status == kOk) continue;
    status = std::max(status, outcomes[k].status);
    failed += (failures++ ? ", " : "") + jobs[k].input;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failures > 0) {
    print_error(std::to_string(failures) + " of " + std::to_string(outcomes.size()) + " files failed: " + failed);
  } else if (!settings.quiet) {
    std::ostringstream summary;
    summary << outcomes.size() << " files done in " << std::fixed;
    summary.precision(1);
    summary << seconds << " s";
    print_note(summary.str());
  }
  return status;
}

}  // namespace
}  // namespace curvesmooth::cli

int main(int argc, char** argv) {
  using namespace curvesmooth::cli;
  restart_with_huge_pages(argv);
  keep_freed_memory();
  try {
    return run(argc, argv);
  } catch (const Failure& failure) {
    print_error(failure.message);
    return failure.status;
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
  } catch (const std::exception& e) {
    print_error(e.what());
  } catch (...) {
    print_error("unknown failure");
  }
  return kFailed;
}
