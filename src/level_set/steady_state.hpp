#pragma once
#include <cmath>

namespace curvesmooth {

/// Steady-state test independent of the step size: compares the energy at checkpoints at least one
/// window of pseudo-time apart (a step longer than the window is its own checkpoint).
class SteadyStateTest {
 public:
  SteadyStateTest(double window, double tol) : window_(window), tol_(tol) {}

  /// True when a checkpoint is due at pseudo-time t.
  bool due(double t) const { return t - last_time_ >= window_ * (1.0 - 1e-12); }

  /// Records the energy at a checkpoint; returns true when the change since the last one is below tol.
  bool steady(double t, double energy) {
    const bool first = !has_last_;
    const double change = std::abs(energy - last_energy_) / std::max(std::abs(energy), 1e-300);
    last_time_ = t;
    last_energy_ = energy;
    has_last_ = true;
    return !first && change < tol_;
  }

 private:
  double window_, tol_;
  double last_time_ = 0.0, last_energy_ = 0.0;
  bool has_last_ = false;
};

}  // namespace curvesmooth
