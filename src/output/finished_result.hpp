#pragma once
// The output stage of smooth() and smooth_contours(): from the solved, polished phi to the user's mask and
// contours. (The label path has its own: labels/smooth_labels.cpp assembles a partition from every label's phi.)
#include "solve/level_set_solver.hpp"

#include <curvesmooth/smooth.hpp>

namespace curvesmooth {

/// The mask (phi < 0 at pixel centres) and the nested contours of phi's zero set, in pixels of a width x height
/// image, with the rings below the critical disk dropped from both (the radius of the largest lambda each ring
/// sits in, less the polish's largest shift, at least one pixel or the radius) and the diagonal-contact rule
/// applied to the mask. The report is left to the caller.
Result finished_result(const LevelSetSolution& solution, int width, int height, double pixel, double lambda);

}  // namespace curvesmooth
