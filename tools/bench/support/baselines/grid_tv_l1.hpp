#pragma once
#include <opencv2/core.hpp>

namespace curvesmooth::baselines {

/// The product's TV-L1 model solved on the pixel grid instead of an adaptive mesh, as a yardstick for
/// tools/bench_speed. Pixel units throughout (pixel side 1, lambda_px = 2 / radius_px):
///   P(u) = sum_i |(grad u)_i| + lambda_px sum_i |u_i - f_i|,
/// grad by forward differences (0 across the last column and row: Neumann), isotropic TV, minimized by
/// Chambolle-Pock's primal-dual method (J. Math. Imaging Vis. 2011, algorithm 1, theta = 1) with
/// tau = sigma = 1 / sqrt(8) (||grad||^2 < 8), over the box |u - f| <= B as the product (docs/SPEC.md,
/// "Duality gap"), so the dual D(p) = sum_i [q_i f_i - B max(0, |q_i| - lambda_px)], q = -div p, is finite
/// and P(u) - D(p) bounds P(u) - min P.
struct GridTvL1Settings {
  double gap_tol = 1e-5;    // stop when (P(u) - D(p)) / P(u) <= gap_tol: the product's rule (Options::gap_tol)
  long max_steps = 200000;  // iteration cap
  int check_every = 10;     // iterations between two evaluations of the gap (one extra pass each)
  double box_factor = 2.0;  // B = box_factor * 2 / lambda_px, as PrimalDualSettings::box_factor
};

struct GridTvL1Result {
  cv::Mat u;             // CV_64FC1, the last iterate (the one the gap was measured at when converged)
  cv::Mat mask;          // CV_8UC1, 255 where u < 0
  long steps = 0;        // iterations done
  double gap = 0.0;      // last (P(u) - D(p)) / P(u)
  double primal = 0.0;   // P(u) at that check
  bool converged = false;  // the gap rule was met (false: stopped at max_steps)
};

/// f of the mask: signed distance between pixel centres, negative inside. An inside pixel gets
/// -(d - 1/2), d its distance to the nearest outside pixel centre, an outside pixel +(d - 1/2) to the nearest
/// inside one, so the zero set sits on the crack edges and {f < 0} is the mask.
/// \pre mask is CV_8UC1 (non-zero = foreground) with both foreground and background.
cv::Mat pixel_signed_distance(const cv::Mat& mask);

/// P(u) above, for u and f of the same size (CV_64FC1).
double grid_tv_l1_energy(const cv::Mat& u, const cv::Mat& f, double lambda_px);

/// Minimizes P for data f (CV_64FC1), starting from u = f, p = 0.
/// \pre lambda_px > 0.
GridTvL1Result solve_grid_tv_l1(const cv::Mat& f, double lambda_px, const GridTvL1Settings& settings = {});

/// The mask smoothed: f = pixel_signed_distance(mask), result.mask = {u < 0}. An all-background or
/// all-foreground mask comes back unchanged with 0 steps.
GridTvL1Result grid_tv_l1(const cv::Mat& mask, double lambda_px, const GridTvL1Settings& settings = {});

}  // namespace curvesmooth::baselines
