#pragma once
#include <functional>

namespace curvesmooth {

struct CycleStats;  // smooth.hpp

/// How the level-set flow is integrated in pseudo-time (SPEC.md section 3).
enum class Scheme {
  Fast,   // diagonally preconditioned primal-dual solver of the same convex TV-L1 problem (our default)
  Paper,  // the paper's forward-Euler finite-volume step, dt = 1e-6; the reference
};

/// Which mesh the flow is solved on (SPEC.md section 5).
enum class MeshMode {
  Adaptive,  // SOLVE -> SIZING -> MODIFY -> REFINE until the energy converges
  Uniform,   // one near-uniform mesh of size `h`, as in the paper's uniform tables
};

/// Which model the smoother minimizes (docs/SPEC.md; section 2 for the paper's).
enum class Model {
  Polished,  // the paper's TV-L1 model, then a polish of its curve by area-preserving curve-shortening flow
             // (time polish_px^2 / 2), held off at sharp turns: removes the pixel-scale wiggle TV-L1 leaves,
             // changes no topology; our default
  Paper,     // the paper's TV-L1 model alone (polish_px and data_sigma_px are ignored)
};

/// Every knob of the smoother, the ones a user sets first (strength, model, limits), the mesh's and the
/// solver's after. Lengths are normalized (longer image side = 1, SPEC.md section 2) unless the name ends in _px.
struct Options {
  // --- strength ---
  double lambda = 0.0;     // fidelity weight, normalized units; when <= 0 it comes from the radius
  double radius_px = 0.0;  // blobs thinner than about this radius (pixels) vanish: lambda = 2 / (R * p);
                           // 0 (the default) = read R from the mask (--radius auto; docs/SPEC.md section 2, "The
                           // radius read from the data"): from its boundary's wiggle and its specks' sizes
  bool radius_auto = false;  // read the radius from the mask even when radius_px is set; a lambda given wins
  double eps = 1e-6;       // regularizes |grad phi| and |phi - psi0| (SPEC.md section 2)
  bool corners = false;    // keep corners: after a first solve, corners of its curve are detected and
                           // lambda is raised towards each tip as c / distance, with the mesh refined there

  // --- model ---
  Model model = Model::Polished;
  double polish_px = 4.0;  // Model::Polished: after the solve, its curve flows by curvature for t = sigma^2 / 2
                           // (the smoothing of a Gaussian of sigma), sigma = polish_px pixels on images up to
                           // 512 px, the same fraction of the image above, at most 1.5 * radius; 0 = no polish
  double data_sigma_px = 1.0;  // Model::Polished: the fidelity compares with the data mask seen at this Gaussian
                               // scale, {G_sigma * mask > 1/2}, at most radius / 4 and not with corners
                               // (docs/SPEC.md); 0 = the raw mask. Masks only: smooth_contours()
                               // takes its curves as they are
  bool keep_thin = true;       // Model::Polished: parts narrower than the radius but at least 4 widths long (bands,
                               // tentacles, twigs, cracks) are kept, by a lambda that fits their width
                               // (docs/SPEC.md section 2, "Thin parts"); specks of the same width still go

  // --- limits ---
  long long max_pixels = 256LL << 20;  // pixel budget: smooth(), smooth_contours() and smooth_labels() refuse an
                                       // image with more than this width * height (256 Mpx = 16384^2: about
                                       // 5 GB peak at 20 bytes a pixel, README "Reliability")

  // --- progress ---
  std::function<void(const CycleStats&)> on_cycle;  // when set, called after each solve (one cycle of the
                                                    // adaptive loop) with its statistics, on the thread that
                                                    // ran it: smooth_labels() solves labels on several threads
                                                    // at once (threads > 1). An exception it throws ends the smoothing.

  // --- mesh ---
  MeshMode mesh = MeshMode::Adaptive;
  double h = 0.0;                // uniform mode: mesh size; 0 = one pixel
  double h0 = 1.0 / 32.0;        // adaptive mode: size of the initial coarse mesh
  double band_factor = 2.0;      // c: halve the size of vertices with |phi| < c * h (allowed 2 to 4). 2 since issue
                                 // 15: 3 gave the same accuracy tables (96 cases, within 0.01 px) with 20 % more vertices
  double gradation = 1.5;        // largest size ratio allowed along an edge (H-correction)
  double min_size_px = 0.0;      // adaptive mode: never refine below this size (pixels; at most half the radius
                                 // under the polish, a quarter with thin parts, corners or Model::Paper, and a
                                 // quarter of the shorter side). 0 = automatic: 1 px, and under the polish R / 8
                                 // where that is larger (R > 8 px: the smallest arcs, radius R / 2, within R / 256
                                 // px of the mesh's chords). 1 px since issue 15: 0.5 was 1.8 to 4.0 times slower,
                                 // as accurate; R / 8 from R = 8 px since session 31: at R 16 px 4 times faster
  double energy_rel_tol = 1e-4;  // adaptive mode: stop when |E_n - E_{n-1}| / E_{n-1} < tol
  int max_cycles = 10;           // adaptive mode: cycle cap
  long max_vertices = 0;         // adaptive mode: a refinement that would make more vertices is not done, and the
                                 // loop stops on the mesh it has (stop "vertex_budget"); 0 = automatic: the smaller
                                 // of one per image pixel plus 100000 and 24 band_factor (48) per min_size of the
                                 // data's boundary plus 100000 (real shapes need 14 to 22; noise binds the first)

  // --- solver ---
  Scheme scheme = Scheme::Fast;
  double paper_dt = 1e-6;        // forward-Euler step of Scheme::Paper
  int reinit_every = 1000;       // Scheme::Paper: re-initialize phi to a signed distance every N steps (0 = never)
  double steady_window = 0.0;    // pseudo-time window of the steady-state test; 0 = automatic
  double steady_tol = 1e-4;      // Scheme::Paper: steady when the relative energy change over one window is below this
  double gap_tol = 1e-5;         // Scheme::Fast: stop when the duality gap, a bound on the distance to the minimum,
                                 // is below this fraction of the functional (docs/SPEC.md, "Duality gap")
  long max_steps = 2000000;      // step cap of one solve
  int threads = 1;               // threads of the call (every OpenMP loop: the pixel stages, the meshing, the
                                 // solver, the polish; smooth_labels' labels); 0 = all cores. Results are the same
                                 // bits for every value. 1 by default: a library caller chooses its own parallelism
                                 // (one call per core, Dask workers); the CLI uses all cores for one file
                                 // (BENCHMARKS.md, "Threads"). OpenCV's own pool (its filters) is the process's:
                                 // cv::setNumThreads sets it
};

/// lambda in normalized units for an image of the given size: options.lambda when > 0,
/// else 2 / (radius_px * p) with pixel size p = 1 / max(width, height).
/// \throw InvalidInput when lambda and radius are both unusable (NaN, infinite, or <= 0).
double effective_lambda(const Options& options, int width, int height);

/// Checks every option's range; the message names the option and its value.
/// \throw InvalidInput on the first bad option.
void validate(const Options& options);

}  // namespace curvesmooth
