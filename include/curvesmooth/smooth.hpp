#pragma once
#include <curvesmooth/errors.hpp>
#include <curvesmooth/geometry.hpp>
#include <curvesmooth/options.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace curvesmooth {

/// Why the adaptive loop stopped (none of these is an error).
enum class StopReason {
  Converged,   // relative energy change between cycles below energy_rel_tol
  MinSize,     // the next cycle would refine below the finest size (Options::min_size_px, or the automatic one)
  MaxCycles,   // cycle cap reached
  UniformMesh, // uniform mode: one solve, no loop
  Trivial,     // nothing to smooth (empty or full mask)
  VertexBudget,// the next refinement would have gone over Options::max_vertices: solved on the coarser mesh
};

/// One SOLVE on one mesh: the paper's table columns and more.
struct CycleStats {
  int vertices = 0;
  int triangles = 0;
  double min_size = 0.0;       // smallest vertex size (normalized)
  double min_angle_deg = 0.0;  // smallest triangle angle
  double energy = 0.0;         // E(phi) at the end of the solve
  long steps = 0;              // solver steps
  double pseudo_time = 0.0;    // pseudo-time reached
  bool steady = false;         // the solver's stopping rule was met (false = step cap)
  double gap = 0.0;            // primal-dual solver: final duality gap over the functional, a bound on the
                               // relative distance to the minimum (0 for the paper's scheme)
  double solve_seconds = 0.0;
  double remesh_seconds = 0.0; // building this cycle's mesh (sizing, refinement, transfer)
  int zero_plateaus = 0;       // plateaus of phi at 0 the solve left (near-critical blobs, lobes and gaps whose sign
                               // there is the solver's rounding), each decided whole by the curve energy
                               // (docs/SPEC.md section 5, "Plateaus at zero")
};

struct SmoothReport {
  StopReason stop = StopReason::Converged;
  double lambda = 0.0;   // normalized units
  double radius_px = 0.0;  // the smoothing radius it stands for, 2 / (lambda p) pixels (read or given)
  double energy = 0.0;   // final energy, normalized units
  double seconds = 0.0;  // wall time of the whole smoothing
  int vertices = 0;      // vertices of the final mesh
  long vertex_budget = 0;  // adaptive mesh: the budget the loop ran under (Options::max_vertices or the automatic one)
  std::vector<CycleStats> cycles;
  double polish_px = 0.0;       // sigma of the polish applied, pixels (0: none, as with Model::Paper)
  int polish_guard_points = 0;  // where the polish was held off: curve samples (every 0.5 px) at sharp turns,
                                // or with corners the detected corners
  double polish_seconds = 0.0;  // time of the polish (sharp turns, curve flow, phi rebuilt)
  int thin_parts = 0;           // parts of the data narrower than the radius kept for being long (keep_thin)
  int specks_cleared = 0;       // isolated components and holes below the critical disk, cleared from the data
                                // before the mesh (every minimizer removes them; Model::Polished without corners)
  bool radius_auto = false;     // the radius was read from the mask (Options::radius_auto) ...
  double noise_boundary_px = 0.0;  // ... from the boundary's wiggle amplitude ...
  double noise_speck_px = 0.0;     // ... and the largest speck's inscribed radius (pixels)
  double data_sigma_px = 0.0;   // Gaussian scale at which the data mask was compared, pixels (0: the raw mask)
};

struct Result {
  cv::Mat mask;                   // CV_8UC1, 255 where phi < 0 at the pixel centre, except that two
                                  // foreground pixels never touch only at a corner phi puts outside
  std::vector<Contour> contours;  // the smoothed zero level set, pixel coordinates
  SmoothReport report;
};

/// Smooths the boundaries of a binary mask: a single-channel image of any depth, foreground where non-zero
/// (8, 16 and 32-bit integers, signed or not) or > 0.5 (float and double: a 0/1 mask or a probability map,
/// NaN as background).
/// \throw InvalidInput for an empty or multi-channel mask (the message names its type) or a bad option.
Result smooth(const cv::Mat& mask, const Options& options = {});

/// Smooths closed curves given in pixel coordinates inside a width x height image.
/// Inside is decided by the even-odd rule over all rings, so nesting and orientation do not matter.
/// \throw InvalidInput for a ring with fewer than 3 points, non-finite coordinates or a bad size.
Result smooth_contours(const std::vector<Ring>& rings, int width, int height, const Options& options = {});

}  // namespace curvesmooth
