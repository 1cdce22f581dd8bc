#pragma once
#include "corners/corners.hpp"
#include "front/pixel_map.hpp"
#include "level_set/signed_distance.hpp"
#include "mesh/flat_mesh.hpp"
#include "solve/adaptive_settings.hpp"

#include <curvesmooth/options.hpp>
#include <curvesmooth/smooth.hpp>

#include <vector>

namespace curvesmooth {

/// The final state of a level-set smoothing: mesh, phi on it, and the report.
struct LevelSetSolution {
  FlatMesh mesh;
  std::vector<double> phi;   // per vertex
  std::vector<double> psi0;  // per vertex
  SmoothReport report;
  std::vector<Corner> corners;  // issue 6: the tips the corner lambda field was built on (none without corners)
  PixelMap lambda_floor;       // issue 14: the floor that kept thin parts (empty when none)
};

/// Solves the TV-L1 model for closed curves (normalized units) in [0, width] x [0, height], on a uniform mesh
/// or by the adaptive loop as options.mesh says, with the corner phase when options.corners; no polish
/// (model/model.hpp runs the whole model). `pixel` is the pixel size in normalized
/// units (the floor of mesh sizes). lambda is options' effective lambda, already resolved; `floor` raises it
/// where thin parts are kept (front/thin_parts.hpp). `adaptive` and `corner_settings` are the model's
/// (ModelSettings, model/model_settings.hpp), handed down by run_model.
LevelSetSolution solve_level_set(const std::vector<Polyline>& curves, double width, double height, double pixel,
                                 double lambda, const Options& options, const PixelMap& floor = {},
                                 const AdaptiveSettings& adaptive = {}, const CornerSettings& corner_settings = {});

}  // namespace curvesmooth
