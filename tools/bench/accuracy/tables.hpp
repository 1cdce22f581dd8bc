#pragma once
#include "bench/accuracy/cases.hpp"
#include "bench/accuracy/metrics.hpp"

#include <string>
#include <vector>

namespace curvesmooth::bench {

/// One method at one setting, scored on every case.
struct Run {
  std::string family;   // "blur + threshold", "potrace", "ours", ...: a peer's best setting is chosen per family
  std::string setting;  // e.g. "sigma 3 px"
  std::string curve_name;   // what `curve` holds ("contour", "paths"); empty when the method gives a mask only
  bool select_on_curve = false;  // choose the family's best setting by the curve's mean (potrace), else the mask's
  std::vector<Score> mask;   // per case, the output mask on pixel edges
  std::vector<Score> curve;  // per case, the method's own curve; empty when curve_name is empty
};

/// Markdown tables on stdout, one section per noise level: each family at its best single setting for that
/// level (lowest mean distance over the level's cases; a family of one setting, such as our default, keeps it),
/// the thin-part shapes apart, then every setting of every family.
/// \pre every run has one mask score per case, and one curve score per case when it has a curve.
void print_tables(const std::vector<Case>& cases, const std::vector<Run>& runs, const std::vector<NoiseLevel>& levels,
                  const std::vector<std::string>& noises, int size);

}  // namespace curvesmooth::bench
