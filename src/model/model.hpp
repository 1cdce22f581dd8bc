#pragma once
// The smoothing model from curves to a solved, finished phi: the TV-L1 solve (src/solve), then for
// Model::Polished the polish (model/polish_solution.hpp). smooth(), smooth_contours() and the label path all
// run it, so they get the same stages.
#include "solve/level_set_solver.hpp"

namespace curvesmooth {

/// What the caller reads of the finished phi: its sign, and its values only on the triangles its zero set crosses
/// (smooth(): the raster, the contours and the diagonal contacts), or its values everywhere (the label path
/// compares the labels' phi at every pixel). The polish computes only what is read (model/polish.hpp).
enum class PhiReadout { NearZeroSet, Everywhere };

/// solve_level_set, then the polish when options.model is Polished and options.polish_px > 0. Curves and
/// lengths in normalized units, as solve_level_set takes them.
LevelSetSolution run_model(const std::vector<Polyline>& curves, double width, double height, double pixel, double lambda,
                           const Options& options, const PixelMap& floor = {},
                           PhiReadout readout = PhiReadout::Everywhere);

}  // namespace curvesmooth
