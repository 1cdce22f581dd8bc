#pragma once
#include "job.hpp"

namespace curvesmooth::cli {

/// One input through the pipeline: read, threshold (or label mode), smooth, write every output of the
/// job atomically. Never throws: a failure is the outcome's status and one-line message.
Outcome run_job(const Job& job, const Settings& settings);

}  // namespace curvesmooth::cli
