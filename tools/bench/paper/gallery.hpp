#pragma once
#include "bench/paper/experiments.hpp"
#include "solve/level_set_solver.hpp"

#include <string>

namespace curvesmooth::bench {

/// DIR/NAME.png: the input boundary (orange-red) and ours (cyan) over the mask, the final adaptive mesh faint grey.
void write_gallery(const Experiment& e, const LevelSetSolution& ours, const std::string& dir);

}  // namespace curvesmooth::bench
