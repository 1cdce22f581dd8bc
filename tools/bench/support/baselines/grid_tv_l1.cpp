#include "baselines/grid_tv_l1.hpp"

#include <curvesmooth/errors.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

// Why f is the signed distance and not the mask's +-1 indicator: it is the product's psi0, so P is the
// product's functional in pixel units (P_normalized = p^2 P_px) and the relative gap 1e-5 means the same
// thing in both; the box B = 2 (2 / lambda) is then justified (f is 1-Lipschitz, docs/SPEC.md "Duality gap").
// By the coarea formula every level set of u solves the geometric problem for the same level set of f, so
// {u < 0} answers the same question the indicator's {u < 1/2} would; with the indicator P would hold the zero
// level's curve energy alone, and the same 1e-5 would be a far stricter rule than the product's.

namespace curvesmooth::baselines {

namespace {

// sigma * tau * ||grad||^2 < 1 with ||grad||^2 < 8 on any finite grid (Chambolle 2004).
const double kStep = 1.0 / std::sqrt(8.0);

// The dual's term at one pixel: min over |r| <= B of q (f + r) + w |r|.
inline double dual_term(double q, double f, double w, double box) {
  return q * f - box * std::max(0.0, std::abs(q) - w);
}

// -div p at pixel i = (row, column): the adjoint of the forward difference with Neumann sides. px in the last
// column and py in the last row stay 0 (their gradients are 0 and p starts at 0), so they need no test.
inline double minus_div(const double* px, const double* py, int i, int column, int row, int width) {
  double div = px[i] + py[i];
  if (column > 0) div -= px[i - 1];
  if (row > 0) div -= py[i - width];
  return -div;
}

double total_variation(const double* u, int width, int height) {
  double tv = 0.0;
  for (int row = 0; row < height; ++row)
    for (int column = 0; column < width; ++column) {
      const int i = row * width + column;
      const double gx = column + 1 < width ? u[i + 1] - u[i] : 0.0;
      const double gy = row + 1 < height ? u[i + width] - u[i] : 0.0;
      tv += std::sqrt(gx * gx + gy * gy);
    }
  return tv;
}

}  // namespace

cv::Mat pixel_signed_distance(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) throw InvalidInput("pixel_signed_distance: mask must be CV_8UC1");
  const cv::Mat inside = mask != 0, outside = mask == 0;
  // distanceTransform measures from each non-zero pixel to the nearest zero one (exact with MASK_PRECISE).
  cv::Mat to_outside, to_inside;
  cv::distanceTransform(inside, to_outside, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(outside, to_inside, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::Mat f(mask.size(), CV_64FC1);
  for (int row = 0; row < mask.rows; ++row)
    for (int column = 0; column < mask.cols; ++column)
      f.at<double>(row, column) = inside.at<std::uint8_t>(row, column)
                                      ? -(to_outside.at<float>(row, column) - 0.5)
                                      : to_inside.at<float>(row, column) - 0.5;
  return f;
}

double grid_tv_l1_energy(const cv::Mat& u, const cv::Mat& f, double lambda_px) {
  CV_Assert(u.type() == CV_64FC1 && f.type() == CV_64FC1 && u.size() == f.size() && u.isContinuous() &&
            f.isContinuous());
  return total_variation(u.ptr<double>(), u.cols, u.rows) + lambda_px * cv::norm(u, f, cv::NORM_L1);
}

GridTvL1Result solve_grid_tv_l1(const cv::Mat& f_image, double lambda_px, const GridTvL1Settings& settings) {
  if (f_image.empty() || f_image.type() != CV_64FC1) throw InvalidInput("solve_grid_tv_l1: f must be CV_64FC1");
  if (!(lambda_px > 0)) throw InvalidInput("solve_grid_tv_l1: lambda_px must be > 0, got " + std::to_string(lambda_px));
  const cv::Mat f_mat = f_image.isContinuous() ? f_image : f_image.clone();
  const int width = f_mat.cols, height = f_mat.rows, n = width * height;
  const double* f = f_mat.ptr<double>();
  const double w = lambda_px, box = settings.box_factor * 2.0 / lambda_px;
  const double tau = kStep, sigma = kStep;

  GridTvL1Result result;
  result.u = f_mat.clone();
  double* u = result.u.ptr<double>();
  std::vector<double> u_bar(u, u + n), px(n, 0.0), py(n, 0.0);
  result.gap = 1.0;

  for (long step = 0; step < settings.max_steps; ++step) {
    // Dual ascent on u_bar, then the projection on |p_i| <= 1.
    for (int row = 0; row < height; ++row)
      for (int column = 0; column < width; ++column) {
        const int i = row * width + column;
        const double gx = column + 1 < width ? u_bar[i + 1] - u_bar[i] : 0.0;
        const double gy = row + 1 < height ? u_bar[i + width] - u_bar[i] : 0.0;
        double x = px[i] + sigma * gx, y = py[i] + sigma * gy;
        const double length = std::sqrt(x * x + y * y);
        if (length > 1.0) x /= length, y /= length;
        px[i] = x;
        py[i] = y;
      }
    // The gap of (u, p): P(u) - D(p) >= P(u) - min P. When it passes, u is returned as it was measured.
    if (settings.check_every > 0 && step % settings.check_every == 0) {
      double fidelity = 0.0, dual = 0.0;
      for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column) {
          const int i = row * width + column;
          fidelity += std::abs(u[i] - f[i]);
          dual += dual_term(minus_div(px.data(), py.data(), i, column, row, width), f[i], w, box);
        }
      result.primal = total_variation(u, width, height) + w * fidelity;
      result.gap = (result.primal - dual) / std::max(result.primal, 1e-300);
      if (result.gap <= settings.gap_tol) {
        result.converged = true;
        break;
      }
    }
    // Primal descent u - tau K^T p, the prox of tau w |. - f| (a shrink of u - f toward 0) on the box, and the
    // extrapolation u_bar = 2 u_new - u_old.
    for (int row = 0; row < height; ++row)
      for (int column = 0; column < width; ++column) {
        const int i = row * width + column;
        const double moved = u[i] - tau * minus_div(px.data(), py.data(), i, column, row, width) - f[i];
        const double shrunk = std::copysign(std::max(std::abs(moved) - tau * w, 0.0), moved);
        const double u_new = f[i] + std::clamp(shrunk, -box, box);
        u_bar[i] = 2.0 * u_new - u[i];
        u[i] = u_new;
      }
    result.steps = step + 1;
  }
  if (!std::isfinite(result.gap)) throw SolverError("solve_grid_tv_l1: the iterate became non-finite");
  result.mask = result.u < 0;
  return result;
}

GridTvL1Result grid_tv_l1(const cv::Mat& mask, double lambda_px, const GridTvL1Settings& settings) {
  if (mask.empty() || mask.type() != CV_8UC1) throw InvalidInput("grid_tv_l1: mask must be non-empty CV_8UC1");
  const int foreground = cv::countNonZero(mask);
  if (foreground == 0 || foreground == static_cast<int>(mask.total())) {
    GridTvL1Result trivial;
    trivial.mask = (mask != 0);
    return trivial;
  }
  return solve_grid_tv_l1(pixel_signed_distance(mask), lambda_px, settings);
}

}  // namespace curvesmooth::baselines
