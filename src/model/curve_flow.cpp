#include "model/curve_flow.hpp"

#include "first_exception.hpp"
#include "geometry/rings.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace curvesmooth {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool on_side(Vec2 p, double width, double height, double tolerance) {
  return std::abs(p.x) <= tolerance || std::abs(p.x - width) <= tolerance || std::abs(p.y) <= tolerance ||
         std::abs(p.y - height) <= tolerance;
}

// Solves the cyclic tridiagonal system -a_i x_{i-1} + b_i x_i - c_i x_{i+1} = r_i (indices mod n, n >= 3,
// b_i > a_i + c_i >= 0) for two right-hand sides r and s, in place, by the Thomas algorithm and one
// Sherman-Morrison correction for the two corner entries: one sweep of the matrix for both (each side's values
// are those of a solve of its own). `scratch` holds 3 n values.
void solve_cyclic(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c,
                  std::vector<double>& r, std::vector<double>& s, std::vector<double>& scratch) {
  const std::size_t n = r.size();
  double* modified = scratch.data();   // the forward sweep's upper coefficients
  double* z = scratch.data() + n;      // the correction's right-hand side, then its solution
  double* diagonal = scratch.data() + 2 * n;
  const double top_right = -a[0], bottom_left = -c[n - 1], gamma = -b[0];
  for (std::size_t i = 0; i < n; ++i) diagonal[i] = b[i], z[i] = 0.0;
  diagonal[0] -= gamma;
  diagonal[n - 1] -= bottom_left * top_right / gamma;
  z[0] = gamma;
  z[n - 1] = bottom_left;
  // One forward sweep for the three right-hand sides, then the back substitutions.
  double pivot = diagonal[0];
  r[0] /= pivot;
  s[0] /= pivot;
  z[0] /= pivot;
  for (std::size_t i = 1; i < n; ++i) {
    modified[i - 1] = -c[i - 1] / pivot;
    pivot = diagonal[i] + a[i] * modified[i - 1];
    r[i] = (r[i] + a[i] * r[i - 1]) / pivot;
    s[i] = (s[i] + a[i] * s[i - 1]) / pivot;
    z[i] = (z[i] + a[i] * z[i - 1]) / pivot;
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    r[i] -= modified[i] * r[i + 1];
    s[i] -= modified[i] * s[i + 1];
    z[i] -= modified[i] * z[i + 1];
  }
  const double denominator = 1.0 + z[0] + top_right * z[n - 1] / gamma;
  const double r_factor = (r[0] + top_right * r[n - 1] / gamma) / denominator;
  const double s_factor = (s[0] + top_right * s[n - 1] / gamma) / denominator;
  for (std::size_t i = 0; i < n; ++i) r[i] -= r_factor * z[i], s[i] -= s_factor * z[i];
}

// Drops the points nearer than `merge_length` to the last point kept, with their weights; points on a side
// (weight 0 there) are kept. Without tangential motion the flow crowds points where the curve shortens most
// (a retreating tip gathers its cap into one spot), and such a crowd would cross itself at rounding's scale.
void merge_close_points(Polyline& ring, std::vector<double>& w, const std::vector<bool>& fixed_in,
                        std::vector<bool>& fixed, double merge_length) {
  std::size_t kept = 0;
  std::vector<bool> kept_fixed;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (kept > 0 && !fixed_in[i] && distance(ring[i], ring[kept - 1]) < merge_length) continue;
    ring[kept] = ring[i], w[kept] = w[i];
    kept_fixed.push_back(fixed_in[i]);
    ++kept;
  }
  while (kept > 3 && !kept_fixed[kept - 1] && distance(ring[kept - 1], ring[0]) < merge_length)
    --kept, kept_fixed.pop_back();
  ring.resize(kept), w.resize(kept);
  fixed = std::move(kept_fixed);
}

// Moves the free points of `ring` along their normals by delta w_i, with delta such that the ring's twice
// signed area is `target` again (to first order; a few rounds make it exact to rounding).
void restore_area(Polyline& ring, const std::vector<double>& w, double target) {
  const std::size_t n = ring.size();
  std::vector<Vec2> gradient(n);
  for (int round = 0; round < 3; ++round) {
    double weighted = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 prev = ring[(i + n - 1) % n], next = ring[(i + 1) % n];
      gradient[i] = {next.y - prev.y, prev.x - next.x};  // d(twice area) / d(point i)
      weighted += w[i] * norm(gradient[i]);
    }
    const double missing = target - twice_signed_area(ring);
    if (!(weighted > 0.0) || missing == 0.0) return;
    const double delta = missing / weighted;
    for (std::size_t i = 0; i < n; ++i) {
      const double length = norm(gradient[i]);
      if (length > 0.0) ring[i] = ring[i] + (delta * w[i] / length) * gradient[i];
    }
  }
}

}  // namespace

std::vector<Polyline> curve_shortening_flow(std::vector<Polyline> rings, const std::vector<double>& weight, double t,
                                            int steps, double width, double height, double side_tolerance,
                                            double merge_length, double lifetime_share) {
  if (!(t > 0.0) || steps < 1) return rings;
  std::vector<std::size_t> first(rings.size() + 1, 0);  // ring k's first point in `weight`
  for (std::size_t k = 0; k < rings.size(); ++k) first[k + 1] = first[k] + rings[k].size();
  const long count = static_cast<long>(rings.size());
  // Each ring flows on its own, so the threads take rings (small ones in batches) with their own scratch.
  FirstException failure;
#pragma omp parallel
  {
    std::vector<double> a, b, c, x, y, w, scratch, length;
    std::vector<bool> fixed, merged_fixed;
#pragma omp for schedule(dynamic, 8)
    for (long k = 0; k < count; ++k) failure.run([&] {
      Polyline& ring = rings[k];
      const std::size_t offset = first[k];
      if (ring.size() < 3) return;
      const double area = twice_signed_area(ring);
      // Gauss-Bonnet: the flow takes area from a simple closed curve at 2 pi, so the ring would vanish at
      // |A| / 2 pi; flowed that long, a small ring collapses and its area, given back, blows it up. It flows for
      // at most `lifetime_share` of that.
      const double ring_step = std::min(t, lifetime_share * 0.5 * std::abs(area) / (2.0 * kPi)) / steps;
      Polyline flowed = ring;
      fixed.resize(ring.size());
      w.resize(ring.size());
      for (std::size_t i = 0; i < ring.size(); ++i) {
        fixed[i] = on_side(ring[i], width, height, side_tolerance);
        w[i] = fixed[i] ? 0.0 : weight[offset + i];
      }
      merge_close_points(flowed, w, fixed, merged_fixed, merge_length);
      for (int s = 0; s < steps && flowed.size() >= 3; ++s) {
        const std::size_t n = flowed.size();
        a.resize(n), b.resize(n), c.resize(n), x.resize(n), y.resize(n), length.resize(n), scratch.resize(3 * n);
        for (std::size_t i = 0; i < n; ++i) length[i] = distance(flowed[i], flowed[(i + 1) % n]);
        for (std::size_t i = 0; i < n; ++i) {
          const double before = length[(i + n - 1) % n], after = length[i];
          const double dual = 0.5 * (before + after);
          const bool moves = w[i] > 0.0 && before > 0.0 && after > 0.0;
          a[i] = moves ? ring_step * w[i] / (dual * before) : 0.0;
          c[i] = moves ? ring_step * w[i] / (dual * after) : 0.0;
          b[i] = 1.0 + a[i] + c[i];
          x[i] = flowed[i].x;
          y[i] = flowed[i].y;
        }
        solve_cyclic(a, b, c, x, y, scratch);
        for (std::size_t i = 0; i < n; ++i) flowed[i] = {x[i], y[i]};
        fixed.swap(merged_fixed);
        merge_close_points(flowed, w, fixed, merged_fixed, merge_length);
      }
      if (flowed.size() < 3) return;
      restore_area(flowed, w, area);
      ring = std::move(flowed);
    });
  }
  failure.rethrow();
  return rings;
}

}  // namespace curvesmooth
