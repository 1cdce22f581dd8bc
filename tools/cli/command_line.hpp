#pragma once
#include "job.hpp"

#include <vector>

namespace curvesmooth::cli {

/// The command line, parsed and checked before any work: every value's range, the options that do not apply in
/// the mode, and every output path (its type, folder, writability, and that it is not the input).
struct CommandLine {
  int exit_status = -1;  // >= 0: nothing to run, exit with this (--help, --version)
  Settings settings;
  std::vector<Job> jobs;  // one per input file
  bool folder_mode = false;
  int cores = 1;  // of this machine
  std::string coco;  // folder mode: the one COCO file of all inputs (each job's outcome carries its part)
};

/// \throw Failure (kBadUsage, kBadInput or kFailed) with one line naming the option or path.
CommandLine parse_command_line(int argc, char** argv);

}  // namespace curvesmooth::cli
