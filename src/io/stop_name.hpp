#pragma once
#include <curvesmooth/smooth.hpp>

namespace curvesmooth {

/// The name a stop reason has in the stats JSON (binary and label mode alike).
inline const char* stop_name(StopReason stop) {
  switch (stop) {
    case StopReason::Converged: return "converged";
    case StopReason::MinSize: return "min_size";
    case StopReason::MaxCycles: return "max_cycles";
    case StopReason::UniformMesh: return "uniform_mesh";
    case StopReason::Trivial: return "trivial";
    case StopReason::VertexBudget: return "vertex_budget";
  }
  return "unknown";
}

}  // namespace curvesmooth
