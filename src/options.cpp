#include <curvesmooth/errors.hpp>
#include <curvesmooth/options.hpp>

#include "critical_radius.hpp"
#include "format_number.hpp"
#include "model/auto_radius.hpp"
#include "model/model_settings.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvesmooth {

namespace {
void require(bool ok, const char* name, const char* rule, double value) {
  if (!ok) throw InvalidInput(std::string(name) + " must be " + rule + ", got " + format_number(value));
}
}  // namespace

void validate(const Options& o) {
  require(std::isfinite(o.lambda) && o.lambda >= 0.0, "lambda", "finite and >= 0 (0 = use the radius)", o.lambda);
  if (!(o.lambda > 0.0))
    require(std::isfinite(o.radius_px) && o.radius_px >= 0.0, "radius", "finite and >= 0 (0 = read from the mask)",
            o.radius_px);
  require(std::isfinite(o.eps) && o.eps > 0.0, "eps", "finite and > 0", o.eps);
  require(std::isfinite(o.paper_dt) && o.paper_dt > 0.0, "paper_dt", "finite and > 0", o.paper_dt);
  require(o.reinit_every >= 0, "reinit_every", ">= 0", o.reinit_every);
  require(std::isfinite(o.steady_window) && o.steady_window >= 0.0, "steady_window", "finite and >= 0", o.steady_window);
  require(std::isfinite(o.steady_tol) && o.steady_tol > 0.0, "steady_tol", "finite and > 0", o.steady_tol);
  require(std::isfinite(o.gap_tol) && o.gap_tol > 0.0, "gap_tol", "finite and > 0", o.gap_tol);
  require(o.threads >= 0, "threads", ">= 0 (0 = all cores)", o.threads);
  require(o.max_vertices >= 0, "max_vertices", ">= 0 (0 = automatic)", static_cast<double>(o.max_vertices));
  require(o.max_steps > 0, "max_steps", "> 0", static_cast<double>(o.max_steps));
  require(std::isfinite(o.h) && o.h >= 0.0, "h", "finite and >= 0 (0 = one pixel)", o.h);
  require(std::isfinite(o.h0) && o.h0 > 0.0 && o.h0 <= 1.0, "h0", "in (0, 1]", o.h0);
  require(o.band_factor >= 2.0 && o.band_factor <= 4.0, "band_factor", "in [2, 4]", o.band_factor);
  require(o.gradation > 1.0 && o.gradation <= 4.0, "gradation", "in (1, 4]", o.gradation);
  // Below 0.1 px the mesh grows like 1 / min_size^2 near the curve for no visible gain (1e-300 ran 97 s).
  require(o.min_size_px == 0.0 || (std::isfinite(o.min_size_px) && o.min_size_px >= 0.1), "min_size_px",
          "0 (automatic) or finite and >= 0.1", o.min_size_px);
  require(std::isfinite(o.energy_rel_tol) && o.energy_rel_tol > 0.0, "energy_rel_tol", "finite and > 0", o.energy_rel_tol);
  require(o.max_cycles >= 1, "max_cycles", ">= 1", o.max_cycles);
  require(o.model == Model::Polished || o.model == Model::Paper, "model", "Polished or Paper",
          static_cast<double>(o.model));
  require(std::isfinite(o.polish_px) && o.polish_px >= 0.0 && o.polish_px <= 64.0, "polish_px",
          "in [0, 64] (0 = no polish)", o.polish_px);
  require(std::isfinite(o.data_sigma_px) && o.data_sigma_px >= 0.0 && o.data_sigma_px <= 16.0, "data_sigma_px",
          "in [0, 16] (0 = the raw mask)", o.data_sigma_px);
  require(o.max_pixels > 0, "max_pixels", "> 0", static_cast<double>(o.max_pixels));
}

double effective_lambda(const Options& options, int width, int height) {
  validate(options);
  if (width <= 0 || height <= 0)
    throw InvalidInput("image size must be positive, got " + std::to_string(width) + " x " + std::to_string(height));
  if (options.lambda > 0.0) return options.lambda;
  const double pixel = 1.0 / std::max(width, height);
  // Read from the mask later (model/auto_radius.hpp): until then, the radius of a mask with no noise.
  if (reads_radius(options)) return lambda_for_radius_px(model_settings().auto_radius.noise.min_radius_px, pixel);
  return lambda_for_radius_px(options.radius_px, pixel);
}

}  // namespace curvesmooth
